#include "formats/write_drawing_set_pdf.h"

#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "fabricate/cutting_plan.h"
#include "fabricate/key_plan.h"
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

WrittenSet written_set(const std::string& test, SheetSize size, const testing::VaultPackageOptions& vault = {}) {
  WrittenSet w{testing::vault_package(vault), {}, {}, fresh_temp_dir(test) / "set.pdf"};
  w.package.job.project_name = "Test vault roof";
  w.package.job.client = "Acme Estates";
  w.package.job.drawing_prefix = "VR";
  w.package.job.revision = "C";
  w.package.job.issue_date = "2026-03-14";
  w.package.job.drawn_by = "AB";
  w.package.job.checked_by = "CD";
  w.plan = cutting_plan(w.package);
  const auto area = drawing_area_mm(size);
  w.key = key_plan(w.package, {.area_width_mm = area[0], .area_height_mm = area[1]});
  write_drawing_set_pdf(w.pdf, w.package, w.plan, w.key, {.sheet = size});
  return w;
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

// The sheets the set must have: the cover, per view an overview when it spans several sheets and
// its sheets, a sheet per type, a sheet per stock sheet.
int expected_pages(const WrittenSet& w) {
  int pages = 1 + static_cast<int>(w.package.types.size() + w.key.sheets.size());
  for (const KeyPlanView& v : w.key.views) {
    int tiles = 0;
    for (const KeyPlanSheet& s : w.key.sheets) tiles += s.view == v.view;
    pages += tiles > 1 ? 1 : 0;
  }
  return pages + static_cast<int>(w.plan.sheets.size());
}

int key_pages(const WrittenSet& w) { return expected_pages(w) - 1 - static_cast<int>(w.package.types.size()) - [&] {
  return static_cast<int>(w.plan.sheets.size());
}(); }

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
    for (const char* field : {"Test vault roof", "Acme Estates", "2026-03-14", "AB", "CD", "Revision", "Checked"})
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

TEST(DrawingSetPdf, type_sheets_dimension_nominal_and_cut_edges) {
  const WrittenSet w = written_set("DrawingSetPdf.types", SheetSize::a1);
  const int first = 2 + key_pages(w);
  for (size_t t = 0; t < w.package.types.size(); ++t) {
    const std::string text = pdf_text(w.pdf, first + static_cast<int>(t), first + static_cast<int>(t));
    const CutTriangle& cut = w.plan.types[t].cut;
    // Every edge in the edge table, nominal and cut; the dimension on c0–c1 (horizontal: pdftotext
    // drops slanted text) names both.
    for (int k = 0; k < 3; ++k) {
      char nominal[64], cut_len[64];
      std::snprintf(nominal, sizeof nominal, "%.1f", (cut.nominal_mm[(k + 1) % 3] - cut.nominal_mm[k]).norm());
      std::snprintf(cut_len, sizeof cut_len, "%.1f", (cut.cut_mm[(k + 1) % 3] - cut.cut_mm[k]).norm());
      EXPECT_NE(text.find(nominal), std::string::npos) << nominal;
      EXPECT_NE(text.find(cut_len), std::string::npos) << cut_len;
      if (k == 0) {
        EXPECT_NE(text.find(std::string("nominal l0 = ") + nominal), std::string::npos) << nominal;
        EXPECT_NE(text.find(std::string("cut l0 = ") + cut_len), std::string::npos) << cut_len;
      }
    }
    EXPECT_NE(text.find("Quantity " + std::to_string(w.package.types[t].count)), std::string::npos);
    EXPECT_NE(text.find("Glass make-up"), std::string::npos);
  }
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
  for (const int page : {2, 2 + keys, 2 + keys + static_cast<int>(w.package.types.size())})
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
