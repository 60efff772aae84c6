#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "core/errors.h"
#include "fabricate/cutting_plan.h"
#include "fabricate/key_plan.h"
#include "formats/write_assembly_glb.h"
#include "formats/write_assembly_ifc.h"
#include "formats/write_cutting_plans.h"
#include "formats/write_drawing_set_pdf.h"
#include "formats/write_drawings.h"
#include "formats/write_report_html.h"
#include "formats/write_schedule_xlsx.h"
#include "tests/support/export_shapes.h"
#include "tests/support/paths.h"

// Every writer refuses a package whose records index past another table (one check they all
// share): a one-line InvalidInput that names the writer and the record, and no file written.

namespace tessella {
namespace {

struct Writer {
  const char* name;  // the message's first word(s)
  std::function<void(const Package&, const CuttingPlan&, const KeyPlan&, const std::filesystem::path&)> write;
};

std::vector<Writer> writers() {
  return {
      {"assembly", [](const Package& p, const CuttingPlan&, const KeyPlan&,
                      const std::filesystem::path& d) { write_assembly_glb((d / "a.glb").string(), p); }},
      {"assembly.ifc", [](const Package& p, const CuttingPlan& c, const KeyPlan&,
                          const std::filesystem::path& d) { write_assembly_ifc((d / "a.ifc").string(), p, c); }},
      {"schedule", [](const Package& p, const CuttingPlan& c, const KeyPlan&,
                      const std::filesystem::path& d) { write_schedule_xlsx((d / "s.xlsx").string(), p, c); }},
      {"report", [](const Package& p, const CuttingPlan&, const KeyPlan&,
                    const std::filesystem::path& d) { write_report_html((d / "r.html").string(), p); }},
      {"drawing set", [](const Package& p, const CuttingPlan& c, const KeyPlan& k,
                         const std::filesystem::path& d) { write_drawing_set_pdf(d / "set.pdf", p, c, k); }},
      {"drawings", [](const Package& p, const CuttingPlan&, const KeyPlan&,
                      const std::filesystem::path& d) { write_drawings(p, d / "types"); }},
      {"cutting plans", [](const Package& p, const CuttingPlan& c, const KeyPlan&,
                           const std::filesystem::path& d) { write_cutting_plans(p, c, d / "cutting"); }},
  };
}

struct Corruption {
  std::string record;  // what the message must say
  std::function<void(Package&)> apply;
};

std::vector<Corruption> corruptions(const Package& good) {
  const int panels = static_cast<int>(good.panels.size());
  const std::string node4 = "node " + std::to_string(good.nodes[4].index);
  const std::string node5 = "node " + std::to_string(good.nodes[5].index);
  return {
      {"panel " + good.panels[3].id + " has type index", [](Package& p) { p.panels[3].type = static_cast<int>(p.types.size()); }},
      {"panel " + good.panels[0].id + " has a neighbour", [panels](Package& p) { p.panels[0].neighbours.push_back(panels); }},
      {"joint " + good.joints[1].id + " has a panel", [panels](Package& p) { p.joints[1].panel_b = panels; }},
      {"joint " + good.joints[2].id + " has a node", [](Package& p) { p.joints[2].node_u = -1; }},
      {"member " + good.members[0].id + " has a node",
       [](Package& p) { p.members[0].node_v = static_cast<int>(p.nodes.size()); }},
      {node4 + " has a panel", [panels](Package& p) { p.nodes[4].panels.push_back(panels + 7); }},
      {node5 + " has a member", [](Package& p) { p.nodes[5].members.push_back(-3); }},
  };
}

TEST(PackageReferences, every_writer_refuses_every_index_out_of_range_in_one_line_and_writes_nothing) {
  const Package good = testing::vault_package();
  const CuttingPlan plan = cutting_plan(good);
  const KeyPlan key = key_plan(good);
  ASSERT_GT(good.members.size(), 0u);
  ASSERT_GT(good.nodes.size(), 5u);
  int case_index = 0;
  for (const Corruption& corruption : corruptions(good)) {
    Package bad = good;
    corruption.apply(bad);
    for (const Writer& writer : writers()) {
      const auto dir = testing::fresh_temp_dir("package_references_" + std::to_string(case_index++));
      try {
        writer.write(bad, plan, key, dir);
        ADD_FAILURE() << writer.name << " accepted a package with a bad " << corruption.record << " reference";
      } catch (const InvalidInput& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind(std::string(writer.name) + ": ", 0), 0u) << message;
        EXPECT_NE(message.find(corruption.record), std::string::npos) << message;
        EXPECT_NE(message.find("out of range"), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
      }
      EXPECT_TRUE(std::filesystem::is_empty(dir)) << writer.name << " left files for a bad " << corruption.record;
    }
  }
}

TEST(PackageReferences, every_writer_accepts_the_sound_package) {
  const Package good = testing::vault_package();
  const CuttingPlan plan = cutting_plan(good);
  const KeyPlan key = key_plan(good);
  for (const Writer& writer : writers()) {
    const auto dir = testing::fresh_temp_dir(std::string("package_references_good_") + writer.name);
    EXPECT_NO_THROW(writer.write(good, plan, key, dir)) << writer.name;
    EXPECT_FALSE(std::filesystem::is_empty(dir)) << writer.name;
  }
}

}  // namespace
}  // namespace tessella
