#include "formats/write_drawing_set_pdf.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "examples/membrane.h"
#include "fabricate/build_package.h"
#include "fabricate/cutting_plan.h"
#include "fabricate/key_plan.h"
#include "tests/support/fab_shapes.h"
#include "tests/support/export_shapes.h"
#include "tests/support/paths.h"

namespace tessella {
namespace {

using testing::fresh_temp_dir;
using testing::quoted;
using testing::run_command;

constexpr double points_per_mm = 72.0 / 25.4;

struct WrittenSet {
  Package package;
  CuttingPlan plan;
  KeyPlan key;
  std::filesystem::path pdf;
};

void write_set(WrittenSet& w, SheetSize size, TypeSheets type_sheets) {
  w.plan = cutting_plan(w.package);
  const auto area = drawing_area_mm(size);
  w.key = key_plan(w.package, {.area_width_mm = area[0], .area_height_mm = area[1]});
  write_drawing_set_pdf(w.pdf, w.package, w.plan, w.key, {.sheet = size, .type_sheets = type_sheets});
}

WrittenSet written_set(const std::string& test, SheetSize size, const testing::VaultPackageOptions& vault = {},
                       TypeSheets type_sheets = TypeSheets::packed) {
  WrittenSet w{testing::vault_package(vault), {}, {}, fresh_temp_dir(test) / "set.pdf"};
  w.package.job.project_name = "Test vault roof";
  w.package.job.client = "Acme Estates";
  w.package.job.drawing_prefix = "VR";
  w.package.job.revision = "C";
  w.package.job.issue_date = "2026-03-14";
  w.package.job.drawn_by = "AB";
  w.package.job.checked_by = "CD";
  w.package.job.status = "FOR CONSTRUCTION";
  w.package.job.revisions = {{"A", "2026-01-10", "For tender"}, {"B", "2026-02-20", "For approval"},
                             {"C", "2026-03-14", "For construction"}};
  write_set(w, size, type_sheets);
  return w;
}

// The built-in membrane with every panel a type of its own (what a layout that repeats nothing
// gives), scaled to the demo's 0.8 m mean edge: many types of similar size, as on a real job.
WrittenSet membrane_set(const std::string& test, int triangles, SheetSize size, TypeSheets type_sheets) {
  Mesh mesh = make_membrane(triangles);
  double edges = 0.0;
  for (int f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) edges += (mesh.V.row(mesh.F(f, k)) - mesh.V.row(mesh.F(f, (k + 1) % 3))).norm();
  mesh.V *= 0.8 / (edges / (3.0 * mesh.F.rows()));
  WrittenSet w{build_package(testing::one_type_per_face(mesh), {}), {}, {}, fresh_temp_dir(test) / "set.pdf"};
  w.package.job.issue_date = "2026-03-14";
  write_set(w, size, type_sheets);
  return w;
}

std::string pdf_text(const std::filesystem::path& pdf, int first, int last);

// pdftotext -bbox of one page: every word with its box in paper mm (y down from the top).
struct Word {
  std::string text;
  double x0, y0, x1, y1;
};
std::vector<Word> page_words(const std::filesystem::path& pdf, int page) {
  const auto r = run_command("pdftotext -bbox -f " + std::to_string(page) + " -l " + std::to_string(page) + " " +
                             quoted(pdf) + " -");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::vector<Word> words;
  const std::regex word(R"re(<word xMin="([0-9.]+)" yMin="([0-9.]+)" xMax="([0-9.]+)" yMax="([0-9.]+)">([^<]*)</word>)re");
  for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), word); it != std::sregex_iterator(); ++it)
    words.push_back({(*it)[5], std::stod((*it)[1]) / points_per_mm, std::stod((*it)[2]) / points_per_mm,
                     std::stod((*it)[3]) / points_per_mm, std::stod((*it)[4]) / points_per_mm});
  return words;
}

// The text of every page, in order.
std::vector<std::string> page_texts(const std::filesystem::path& pdf, int pages) {
  const std::string all = pdf_text(pdf, 1, pages);  // one run; pages end in a form feed
  std::vector<std::string> texts;
  for (size_t at = 0; texts.size() < static_cast<size_t>(pages);) {
    const size_t end = std::min(all.find('\f', at), all.size());
    texts.push_back(all.substr(at, end - at));
    at = end + 1;
  }
  return texts;
}

int pdf_pages(const std::filesystem::path& pdf, double& width_pt, double& height_pt) {
  const auto r = run_command("pdfinfo " + quoted(pdf));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::smatch m;
  EXPECT_TRUE(std::regex_search(r.out, m, std::regex(R"(Page size:\s+([0-9.]+) x ([0-9.]+) pts)"))) << r.out;
  width_pt = std::stod(m[1]), height_pt = std::stod(m[2]);
  EXPECT_TRUE(std::regex_search(r.out, m, std::regex(R"(Pages:\s+([0-9]+))"))) << r.out;
  return std::stoi(m[1]);
}

std::string pdf_text(const std::filesystem::path& pdf, int first, int last) {
  const auto r = run_command("pdftotext -f " + std::to_string(first) + " -l " + std::to_string(last) + " " +
                             quoted(pdf) + " -");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.out;
}

// The vault's few stock sheets share one cutting sheet (a page holds at least two stock sheets on
// A1 and A3 at 1:25, the scale the vault's 1 m parts keep legible IDs at).
int cutting_pages(const WrittenSet& w) { return w.plan.sheets.empty() ? 0 : 1; }

// The sheets the set must have: the cover, per view an overview when it spans several sheets and
// its sheets, `type_pages` type sheets, the cutting sheets (the vault's register fits its cover).
int expected_pages(const WrittenSet& w, int type_pages = 1) {
  int pages = 1 + type_pages + static_cast<int>(w.key.sheets.size());
  for (const KeyPlanView& v : w.key.views) {
    int tiles = 0;
    for (const KeyPlanSheet& s : w.key.sheets) tiles += s.view == v.view;
    pages += tiles > 1 ? 1 : 0;
  }
  return pages + cutting_pages(w);
}

int key_pages(const WrittenSet& w) { return expected_pages(w, 0) - 1 - cutting_pages(w); }

TEST(DrawingSetPdf, has_every_sheet_on_iso_a1_with_a_full_title_block) {
  const WrittenSet w = written_set("DrawingSetPdf.a1", SheetSize::a1);
  double width = 0, height = 0;
  const int pages = pdf_pages(w.pdf, width, height);
  EXPECT_EQ(pages, expected_pages(w));
  EXPECT_NEAR(width, 841.0 * points_per_mm, 0.5);
  EXPECT_NEAR(height, 594.0 * points_per_mm, 0.5);
  for (int page = 1; page <= pages; ++page) {
    SCOPED_TRACE("page " + std::to_string(page));
    const std::string text = pdf_text(w.pdf, page, page);
    for (const char* field : {"Test vault roof", "Acme Estates", "2026-03-14", "AB", "CD", "Revision", "Checked",
                              "FOR CONSTRUCTION", "For tender", "2026-02-20", "For approval"})
      EXPECT_NE(text.find(field), std::string::npos) << field;
    char number[16];
    std::snprintf(number, sizeof number, "VR-%03d", page);
    EXPECT_NE(text.find(number), std::string::npos) << number;
    EXPECT_NE(text.find(std::to_string(page) + " of " + std::to_string(pages)), std::string::npos);
  }
}

TEST(DrawingSetPdf, key_plans_name_every_panel_with_its_sequence_and_face) {
  const WrittenSet w = written_set("DrawingSetPdf.ids", SheetSize::a1);
  ASSERT_FALSE(w.key.views.empty());
  const std::string text = pdf_text(w.pdf, 2, 1 + key_pages(w));
  for (const Panel& panel : w.package.panels) {
    EXPECT_NE(text.find(panel.id), std::string::npos) << panel.id;
    const std::string info = std::to_string(panel.sequence) + (panel.is_back ? " B" : " F");
    EXPECT_NE(text.find(info), std::string::npos) << panel.id << ": " << info << " on view "
                                                   << key_view_name(w.key.view_of_panel[&panel - &w.package.panels[0]]);
  }
  EXPECT_NE(text.find("START Z1"), std::string::npos);
  EXPECT_NE(text.find("--no-mirror"), std::string::npos);  // the mirror policy names the option
}

// Packed: every type on the one type sheet with its ID, quantities, CUT and reference NOMINAL
// edges (the horizontal c0–c1 dimension names both; pdftotext drops slanted text) and angles.
// One per sheet (`--type-sheets one`): each type alone on its sheet, with the same figures.
TEST(DrawingSetPdf, type_sheets_dimension_cut_edges_with_the_nominal_as_reference) {
  for (const TypeSheets mode : {TypeSheets::packed, TypeSheets::one}) {
    SCOPED_TRACE(mode == TypeSheets::packed ? "packed" : "one");
    const WrittenSet w = written_set(std::string("DrawingSetPdf.types_") + (mode == TypeSheets::packed ? "packed" : "one"),
                                     SheetSize::a1, {}, mode);
    const int types = static_cast<int>(w.package.types.size());
    const int type_pages = mode == TypeSheets::packed ? 1 : types;
    double width = 0, height = 0;
    EXPECT_EQ(pdf_pages(w.pdf, width, height), expected_pages(w, type_pages));
    const int first = 2 + key_pages(w);
    for (int t = 0; t < types; ++t) {
      const int page = first + (mode == TypeSheets::packed ? 0 : t);
      const std::string text = pdf_text(w.pdf, page, page);
      const PanelType& type = w.package.types[t];
      const CutTriangle& cut = w.plan.types[t].cut;
      for (int k = 0; k < 3; ++k) {
        char nominal[64], cut_len[64];
        std::snprintf(nominal, sizeof nominal, "%.1f", (cut.nominal_mm[(k + 1) % 3] - cut.nominal_mm[k]).norm());
        std::snprintf(cut_len, sizeof cut_len, "%.1f", (cut.cut_mm[(k + 1) % 3] - cut.cut_mm[k]).norm());
        EXPECT_NE(text.find(cut_len), std::string::npos) << cut_len;
        EXPECT_NE(text.find(nominal), std::string::npos) << nominal;
        if (k > 0) continue;
        if (mode == TypeSheets::packed) {
          EXPECT_NE(text.find(std::string("CUT ") + cut_len), std::string::npos) << cut_len;
          EXPECT_NE(text.find(std::string("NOMINAL (") + nominal + ")"), std::string::npos) << nominal;
        } else {
          EXPECT_NE(text.find(std::string("CUT l0 = ") + cut_len), std::string::npos) << cut_len;
          EXPECT_NE(text.find(std::string("NOMINAL l0 = ") + nominal + " REF"), std::string::npos) << nominal;
        }
      }
      char angle[32];
      std::snprintf(angle, sizeof angle, "%.2f\u00b0", type.angles_deg[0]);
      EXPECT_NE(text.find(angle), std::string::npos) << angle;
      if (mode == TypeSheets::packed) {
        EXPECT_NE(text.find("KEY PLANS"), std::string::npos);
        EXPECT_NE(text.find(std::to_string(type.count) + " panels: " + std::to_string(type.front_count) + " F, " +
                            std::to_string(type.back_count) + " B"),
                  std::string::npos);
      } else {
        EXPECT_NE(text.find("Quantity " + std::to_string(type.count)), std::string::npos);
        for (int other = 0; other < types; ++other)  // one type per sheet
          if (other != t) EXPECT_EQ(text.find("Type " + w.package.types[other].id), std::string::npos);
      }
    }
  }
}

// A set of 150 types, each a panel of its own, on A1: the demo's triangles (0.8 m mean edge, the
// longest 1.4 m) fit a 4 × 3 grid at 1:10 — its cells leave 159 × 99 mm of drawing room at
// 3.5 mm text, so every type whose box fits 1.59 × 0.99 m is drawn at 1:10, at least 60 mm long
// when its longest edge is 0.6 m — so the type sheets are at most ⌈types / 12⌉, and every text on
// them is at least 2.5 mm in cap height (DejaVu's cap height is 0.729 of the font size, pdftotext's
// word box 1.164 of it).
TEST(DrawingSetPdf, a_membrane_of_150_types_takes_a_type_sheet_per_twelve_types_and_stays_readable) {
  const WrittenSet w = membrane_set("DrawingSetPdf.membrane_packed", 150, SheetSize::a1, TypeSheets::packed);
  const int types = static_cast<int>(w.package.types.size());
  for (const TypeCutting& tp : w.plan.types) {
    double min_x = 1e300, max_x = -1e300, min_y = 1e300, max_y = -1e300, longest = 0;
    for (int k = 0; k < 3; ++k) {
      const auto& p = tp.cut.nominal_mm[k];
      min_x = std::min(min_x, p.x()), max_x = std::max(max_x, p.x()), min_y = std::min(min_y, p.y()),
      max_y = std::max(max_y, p.y());
      longest = std::max(longest, (tp.cut.nominal_mm[(k + 1) % 3] - p).norm());
    }
    ASSERT_LE(max_x - min_x, 1590.0) << tp.type_id;  // the premise of the bound
    ASSERT_LE(max_y - min_y, 990.0) << tp.type_id;
    ASSERT_GE(longest, 600.0) << tp.type_id;
  }
  // Cutting sheets: at 1:25 a 3210 x 6000 jumbo takes 128 x 240 mm, 6 x 2 to an A1 sheet, where the
  // median part keeps a 2.5 mm ID (0.36 of its inradius on paper) from a 174 mm cut inradius.
  std::vector<double> radii;
  for (const SheetLayout& sheet : w.plan.sheets)
    for (const PlacedPart& part : sheet.parts) {
      const auto& t = part.corners_mm;
      const double a = (t[2] - t[1]).norm(), b = (t[0] - t[2]).norm(), c = (t[1] - t[0]).norm();
      const Eigen::Vector2d e = t[1] - t[0], f = t[2] - t[0];
      radii.push_back(std::abs(e.x() * f.y() - e.y() * f.x()) / (a + b + c));
    }
  std::sort(radii.begin(), radii.end());
  ASSERT_GE(radii[radii.size() / 2], 2.5 / 0.36 * 25);
  const int cutting = (static_cast<int>(w.plan.sheets.size()) + 11) / 12;
  double width = 0, height = 0;
  const int pages = pdf_pages(w.pdf, width, height);
  const std::vector<std::string> texts = page_texts(w.pdf, pages);
  const int register_pages = static_cast<int>(std::count_if(texts.begin(), texts.end(), [](const std::string& t) {
    return t.find("Drawing register, continued from") != std::string::npos;
  }));
  int type_pages = 0;
  for (int page = 1; page <= pages; ++page) {
    const std::string& text = texts[page - 1];
    // A type sheet: its cells' tables (the register lists the sheets' titles too).
    if (text.find("Panel types ") == std::string::npos || text.find("\nANGLES\n") == std::string::npos) continue;
    ++type_pages;
    // The cells' headers, tables, corner names and face marks (horizontal text: pdftotext breaks
    // slanted dimension labels into fragments whose boxes say nothing of their size).
    const std::regex cell_word(R"(CUT|NOMINAL|ANGLES|panels:|[lac][012]|T[0-9]+)");
    for (const Word& word : page_words(w.pdf, page)) {
      if (word.y1 > 594.0 - 10.0 - 50.0 || !std::regex_match(word.text, cell_word)) continue;
      EXPECT_GE(word.y1 - word.y0, 2.5 / 0.729 * 1.164 - 0.01) << "page " << page << ": " << word.text;
    }
  }
  // Every stock sheet on one cutting sheet, with its ID, size and yield.
  std::map<std::string, int> pages_of_stock;
  int cutting_sheets = 0;
  for (const std::string& text : texts) {
    if (text.find("Cutting plan") == std::string::npos || text.find("Drawing list") != std::string::npos) continue;
    ++cutting_sheets;
    for (const SheetLayout& sheet : w.plan.sheets) {
      char line[96];
      std::snprintf(line, sizeof line, "%s %.0f x %.0f, %zu parts, yield %.1f %%", sheet.id.c_str(), sheet.width_mm,
                    sheet.height_mm, sheet.parts.size(), sheet.yield_pct);
      if (text.find(line) != std::string::npos) ++pages_of_stock[sheet.id];
    }
  }
  for (const SheetLayout& sheet : w.plan.sheets) EXPECT_EQ(pages_of_stock[sheet.id], 1) << sheet.id;
  EXPECT_LE(cutting_sheets, cutting);
  EXPECT_GE(type_pages, 1);
  EXPECT_LE(type_pages, (types + 11) / 12);
  EXPECT_LE(pages, 1 + register_pages + static_cast<int>(w.key.sheets.size()) + static_cast<int>(w.key.views.size()) +
                       (types + 11) / 12 + cutting);
}

// Every sheet of the set (number and title) and every type (with the number of the sheet it is
// drawn on) is in the register: on the cover, continued on register sheets — with a type per
// A3 sheet the membrane's set runs to over a hundred sheets.
TEST(DrawingSetPdf, the_register_lists_every_sheet_and_every_type_continued_on_register_sheets) {
  const WrittenSet w = membrane_set("DrawingSetPdf.register", 150, SheetSize::a3, TypeSheets::one);
  double width = 0, height = 0;
  const int pages = pdf_pages(w.pdf, width, height);
  const std::vector<std::string> texts = page_texts(w.pdf, pages);
  std::string register_text = texts[0];
  int continued = 0;
  for (int i = 1; i < pages && texts[i].find("Drawing register, continued from") != std::string::npos; ++i)
    register_text += texts[i], ++continued;
  EXPECT_GE(continued, 1) << "a set of " << pages << " sheets needs more than the cover";
  EXPECT_NE(texts[0].find("This set: " + std::to_string(pages) + " sheets"), std::string::npos);
  for (int page = 1; page <= pages; ++page) {
    char id[16];
    std::snprintf(id, sizeof id, "TS-%03d", page);
    EXPECT_NE(register_text.find(id), std::string::npos) << id;
  }
  for (const PanelType& type : w.package.types) {
    const size_t at = register_text.find("\n" + type.id + "\n");
    EXPECT_NE(at, std::string::npos) << type.id;
  }
  // The titles: each type's sheet by its title.
  for (const PanelType& type : w.package.types)
    EXPECT_NE(register_text.find("Panel type " + type.id + ": shop drawing"), std::string::npos) << type.id;
}

// Key plans of the membrane on A3 (several sheets, match lines): every panel ID is on a key plan,
// every word of a key plan sheet inside the sheet frame and every panel label inside the drawing
// area (none clipped at a match line), no START text over a label, and a panel across a match
// line labelled on each sheet it reaches.
TEST(DrawingSetPdf, key_plan_labels_are_whole_inside_their_sheets_and_clear_of_start_texts) {
  const WrittenSet w = membrane_set("DrawingSetPdf.key_labels", 150, SheetSize::a3, TypeSheets::packed);
  ASSERT_GT(w.key.sheets.size(), 1u) << "the test needs match lines";
  const SheetFormat f = sheet_format(SheetSize::a3);
  const auto area = drawing_area_mm(SheetSize::a3);
  const double ax = 25.0, ay = 15.0;  // the drawing area's corner: frame (20, 10) plus 5 mm clearance
  std::set<std::string> ids;
  int straddling = 0;
  double width = 0, height = 0;
  const int pages = pdf_pages(w.pdf, width, height);
  const std::vector<std::string> texts = page_texts(w.pdf, pages);
  std::map<std::string, int> sheets_of_id;
  for (int page = 1; page <= pages; ++page) {
    const std::string& text = texts[page - 1];
    if (text.find("Key plan: ") == std::string::npos || text.find("Drawing list") != std::string::npos ||
        text.find("zones and sheet grid") != std::string::npos)
      continue;  // not a key plan sheet (the register lists their titles; overviews label no panel)
    const std::vector<Word> words = page_words(w.pdf, page);
    std::vector<Word> labels, starts;
    for (size_t i = 0; i < words.size(); ++i) {
      const Word& word = words[i];
      EXPECT_GE(word.x0, 20.0 - 0.01) << word.text;
      EXPECT_LE(word.x1, f.width_mm - 10.0 + 0.01) << word.text;
      EXPECT_GE(word.y0, 10.0 - 0.01) << word.text;
      EXPECT_LE(word.y1, f.height_mm - 10.0 + 0.01) << word.text;
      if (std::regex_match(word.text, std::regex(R"(T[0-9]+-[0-9]{4})"))) {
        ids.insert(word.text);
        ++sheets_of_id[word.text];
        labels.push_back(word);
        EXPECT_GE(word.x0, ax - 0.01) << word.text;
        EXPECT_LE(word.x1, ax + area[0] + 0.01) << word.text;
        EXPECT_GE(word.y0, ay - 0.01) << word.text;
        EXPECT_LE(word.y1, ay + area[1] + 0.01) << word.text;
      }
      if (word.text == "START" && i + 1 < words.size())
        starts.push_back({"START " + words[i + 1].text, word.x0, std::min(word.y0, words[i + 1].y0),
                          words[i + 1].x1, std::max(word.y1, words[i + 1].y1)});
    }
    for (const Word& start : starts)
      for (const Word& label : labels)
        EXPECT_FALSE(start.x0 < label.x1 && label.x0 < start.x1 && start.y0 < label.y1 && label.y0 < start.y1)
            << "page " << page << ": " << start.text << " over " << label.text;
  }
  for (const Panel& panel : w.package.panels) EXPECT_TRUE(ids.count(panel.id)) << panel.id;
  // A panel whose triangle crosses a tile edge inside the view is labelled on both sheets.
  for (const KeyPlanSheet& sheet : w.key.sheets)
    for (const int p : sheet.drawn) {
      const auto& t = w.key.projected_mm[p];
      bool in = false, out = false;
      for (const auto& q : t) {
        const bool inside = q.x() > sheet.tile_mm[0] && q.x() < sheet.tile_mm[2] && q.y() > sheet.tile_mm[1] &&
                            q.y() < sheet.tile_mm[3];
        (inside ? in : out) = true;
      }
      if (in && out) {
        ++straddling;
        EXPECT_GE(sheets_of_id[w.package.panels[p].id], 2) << w.package.panels[p].id;
      }
    }
  EXPECT_GT(straddling, 0);
}

// Share of dark pixels in the middle of the drawing area of a page rendered at 20 dpi.
double ink_in_drawing_area(const std::filesystem::path& pdf, int page) {
  const auto stem = pdf.parent_path() / ("page" + std::to_string(page));
  const auto r = run_command("pdftoppm -gray -r 20 -f " + std::to_string(page) + " -l " + std::to_string(page) +
                             " -singlefile " + quoted(pdf) + " " + quoted(stem));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string pgm = testing::read_file(stem.string() + ".pgm");
  std::istringstream in(pgm);
  std::string magic;
  int w = 0, h = 0, max = 0;
  in >> magic >> w >> h >> max;
  in.get();
  const size_t offset = static_cast<size_t>(in.tellg());
  EXPECT_EQ(magic, "P5");
  int dark = 0, total = 0;
  for (int y = h / 5; y < h * 3 / 5; ++y)
    for (int x = w / 5; x < w * 4 / 5; ++x, ++total)
      dark += static_cast<unsigned char>(pgm[offset + static_cast<size_t>(y) * w + x]) < 200 ? 1 : 0;
  return total ? static_cast<double>(dark) / total : 0.0;
}

TEST(DrawingSetPdf, renders_ink_in_the_drawing_area_of_key_type_and_cutting_sheets) {
  const WrittenSet w = written_set("DrawingSetPdf.render", SheetSize::a3);
  const int keys = key_pages(w);
  for (const int page : {2, 2 + keys, 2 + keys + 1})
    EXPECT_GT(ink_in_drawing_area(w.pdf, page), 0.01) << "page " << page;
}

// A remeshed run (issue 27): the cover says so under the project line, and its first general note
// says what the figures are measured against; an ordinary package's cover says nothing of it.
TEST(DrawingSetPdf, a_remeshed_package_s_cover_states_its_layout_under_the_project_line) {
  for (const SheetSize size : {SheetSize::a1, SheetSize::a3}) {
    SCOPED_TRACE(size == SheetSize::a1 ? "A1" : "A3");
    Package package = testing::vault_package();
    package.job.project_name = "Test vault roof";
    package.job.issue_date = "2026-03-14";
    package.run.layout = testing::remeshed_layout_record(static_cast<int>(package.panels.size()));
    const CuttingPlan plan = cutting_plan(package);
    const auto area = drawing_area_mm(size);
    const KeyPlan key = key_plan(package, {.area_width_mm = area[0], .area_height_mm = area[1]});
    const auto pdf = fresh_temp_dir(std::string("DrawingSetPdf.layout_") + (size == SheetSize::a1 ? "a1" : "a3")) / "set.pdf";
    write_drawing_set_pdf(pdf, package, plan, key, {.sheet = size});
    const std::string cover = pdf_text(pdf, 1, 1);
    const size_t project = cover.find("Glass panel drawing set"), note = cover.find(package.run.layout->note);
    ASSERT_NE(note, std::string::npos) << cover;
    EXPECT_LT(project, note);
    EXPECT_LT(note, cover.find("Drawing list"));
    const size_t first_note = cover.find("The panels follow a remeshed layout");  // general note 1
    EXPECT_NE(first_note, std::string::npos) << cover;
    EXPECT_LT(first_note, cover.find("All dimensions in millimetres"));
    EXPECT_EQ(pdf_text(pdf, 2, 2).find("remeshed"), std::string::npos);  // the cover says it; the sheets keep their text
  }
  const WrittenSet plain = written_set("DrawingSetPdf.no_layout", SheetSize::a3);
  EXPECT_EQ(pdf_text(plain.pdf, 1, 1).find("remeshed"), std::string::npos);
}

TEST(DrawingSetPdf, a3_sheets_and_byte_identical_reruns) {
  const WrittenSet a = written_set("DrawingSetPdf.a3", SheetSize::a3);
  double width = 0, height = 0;
  EXPECT_EQ(pdf_pages(a.pdf, width, height), expected_pages(a));
  EXPECT_NEAR(width, 420.0 * points_per_mm, 0.5);
  EXPECT_NEAR(height, 297.0 * points_per_mm, 0.5);
  const WrittenSet b = written_set("DrawingSetPdf.a3_again", SheetSize::a3);
  EXPECT_EQ(testing::read_file(a.pdf), testing::read_file(b.pdf));
  const auto r = run_command("pdfinfo " + quoted(a.pdf));
  EXPECT_NE(r.out.find("2026"), std::string::npos) << r.out;  // CreationDate from the issue date
}

}  // namespace
}  // namespace tessella
