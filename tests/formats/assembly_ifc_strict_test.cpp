// assembly.ifc read strictly: web-ifc lets wrong attribute counts and misspelt entities through
// silently, so every line is checked here against the IFC4 (ADD2 TC1) schema subset it uses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include "core/errors.h"
#include "fabricate/cutting_plan.h"
#include "formats/write_assembly_ifc.h"
#include "tests/support/export_readers.h"
#include "tests/support/export_shapes.h"
#include "tests/support/paths.h"
#include "tests/support/step_reader.h"

namespace tessella {
namespace {

using testing::StepEntity;
using testing::StepFileContent;
using testing::StepValue;
using testing::vault_package;

// Explicit attributes in schema order, from the IFC4 ADD2 TC1 EXPRESS schema (inherited first).
// g GlobalId, s string, r reference, l list, e enumeration, n real, i integer, v typed value,
// b boolean, * derived (redeclared DERIVE in a subtype); upper case: OPTIONAL, so $ allowed too.
const std::map<std::string, std::string>& ifc4_subset() {
  static const std::map<std::string, std::string> schema = {
      {"IFCPROJECT", "gRSSSSSLR"},
      {"IFCSITE", "gRSSSRRSELLNSR"},
      {"IFCBUILDING", "gRSSSRRSENNR"},
      {"IFCBUILDINGSTOREY", "gRSSSRRSEN"},
      {"IFCRELAGGREGATES", "gRSSrl"},
      {"IFCRELCONTAINEDINSPATIALSTRUCTURE", "gRSSlr"},
      {"IFCUNITASSIGNMENT", "l"},
      {"IFCSIUNIT", "*eEe"},
      {"IFCGEOMETRICREPRESENTATIONCONTEXT", "SSiNrR"},
      {"IFCGEOMETRICREPRESENTATIONSUBCONTEXT", "SS****rNeS"},
      {"IFCCARTESIANPOINT", "l"},
      {"IFCDIRECTION", "l"},
      {"IFCAXIS2PLACEMENT3D", "rRR"},
      {"IFCAXIS2PLACEMENT2D", "rR"},
      {"IFCLOCALPLACEMENT", "Rr"},
      {"IFCPLATE", "gRSSSRRSE"},
      {"IFCMEMBER", "gRSSSRRSE"},
      {"IFCBUILDINGELEMENTPROXY", "gRSSSRRSE"},
      {"IFCPLATETYPE", "gRSSSLLSSe"},
      {"IFCMEMBERTYPE", "gRSSSLLSSe"},
      {"IFCBUILDINGELEMENTPROXYTYPE", "gRSSSLLSSe"},
      {"IFCRELDEFINESBYTYPE", "gRSSlr"},
      {"IFCREPRESENTATIONMAP", "rr"},
      {"IFCSHAPEREPRESENTATION", "rSSl"},
      {"IFCMAPPEDITEM", "rr"},
      {"IFCCARTESIANTRANSFORMATIONOPERATOR3D", "RRrNR"},
      {"IFCPRODUCTDEFINITIONSHAPE", "SSl"},
      {"IFCPOLYLINE", "l"},
      {"IFCARBITRARYCLOSEDPROFILEDEF", "eSr"},
      {"IFCEXTRUDEDAREASOLID", "rRrn"},
      {"IFCRECTANGLEPROFILEDEF", "eSRnn"},
      {"IFCCIRCLEPROFILEDEF", "eSRn"},
      {"IFCGROUP", "gRSSS"},
      {"IFCRELASSIGNSTOGROUP", "gRSSlEr"},
      {"IFCPROPERTYSET", "gRSSl"},
      {"IFCPROPERTYSINGLEVALUE", "sSVR"},
      {"IFCRELDEFINESBYPROPERTIES", "gRSSlr"},
      {"IFCELEMENTQUANTITY", "gRSSSl"},
      {"IFCQUANTITYLENGTH", "sSRnS"},
      {"IFCQUANTITYAREA", "sSRnS"},
      {"IFCQUANTITYVOLUME", "sSRnS"},
      {"IFCQUANTITYWEIGHT", "sSRnS"},
      {"IFCMATERIAL", "sSS"},
      {"IFCRELASSOCIATESMATERIAL", "gRSSlr"},
      {"IFCCOLOURRGB", "Snnn"},
      {"IFCSURFACESTYLERENDERING", "rNRRRRRRE"},
      {"IFCSURFACESTYLE", "Sel"},
      {"IFCSTYLEDITEM", "RlS"},
  };
  return schema;
}

// Where a reference must point (entity, attribute index → allowed targets).
const std::map<std::pair<std::string, int>, std::set<std::string>>& reference_targets() {
  static const std::map<std::pair<std::string, int>, std::set<std::string>> targets = {
      {{"IFCPLATE", 5}, {"IFCLOCALPLACEMENT"}},
      {{"IFCPLATE", 6}, {"IFCPRODUCTDEFINITIONSHAPE"}},
      {{"IFCMEMBER", 5}, {"IFCLOCALPLACEMENT"}},
      {{"IFCBUILDINGELEMENTPROXY", 5}, {"IFCLOCALPLACEMENT"}},
      {{"IFCLOCALPLACEMENT", 0}, {"IFCLOCALPLACEMENT"}},
      {{"IFCLOCALPLACEMENT", 1}, {"IFCAXIS2PLACEMENT3D"}},
      {{"IFCAXIS2PLACEMENT3D", 0}, {"IFCCARTESIANPOINT"}},
      {{"IFCAXIS2PLACEMENT3D", 1}, {"IFCDIRECTION"}},
      {{"IFCAXIS2PLACEMENT3D", 2}, {"IFCDIRECTION"}},
      {{"IFCRELDEFINESBYTYPE", 5},
       {"IFCPLATETYPE", "IFCMEMBERTYPE", "IFCBUILDINGELEMENTPROXYTYPE"}},
      {{"IFCRELDEFINESBYPROPERTIES", 5}, {"IFCPROPERTYSET", "IFCELEMENTQUANTITY"}},
      {{"IFCRELCONTAINEDINSPATIALSTRUCTURE", 5}, {"IFCBUILDINGSTOREY"}},
      {{"IFCMAPPEDITEM", 0}, {"IFCREPRESENTATIONMAP"}},
      {{"IFCMAPPEDITEM", 1}, {"IFCCARTESIANTRANSFORMATIONOPERATOR3D"}},
      {{"IFCEXTRUDEDAREASOLID", 0},
       {"IFCARBITRARYCLOSEDPROFILEDEF", "IFCRECTANGLEPROFILEDEF", "IFCCIRCLEPROFILEDEF"}},
      {{"IFCSHAPEREPRESENTATION", 0}, {"IFCGEOMETRICREPRESENTATIONSUBCONTEXT"}},
      {{"IFCRELASSOCIATESMATERIAL", 5}, {"IFCMATERIAL"}},
      {{"IFCSTYLEDITEM", 0}, {"IFCEXTRUDEDAREASOLID"}},
      {{"IFCSTYLEDITEM", 1}, {"IFCSURFACESTYLE"}},
  };
  return targets;
}

bool valid_global_id(const std::string& id) {
  static const std::string alphabet =
      "0123456789ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz_$";
  return id.size() == 22 && id[0] >= '0' && id[0] <= '3' &&
         id.find_first_not_of(alphabet) == std::string::npos;
}

bool kind_fits(char kind, const StepValue& v) {
  using K = StepValue::Kind;
  if (kind == '*') return v.kind == K::derived;
  if (std::isupper(static_cast<unsigned char>(kind)) && v.kind == K::unset) return true;
  switch (std::tolower(static_cast<unsigned char>(kind))) {
    case 'g':
      return v.kind == K::string && valid_global_id(v.text);
    case 's':
      return v.kind == K::string;
    case 'r':
      return v.kind == K::ref;
    case 'l':
      return v.kind == K::list && !v.items.empty();  // IFC lists are [1:?]: never ()
    case 'e':
      return v.kind == K::enumeration;
    case 'n':
      return v.kind == K::real;
    case 'i':
      return v.kind == K::integer;
    case 'v':
      return v.kind == K::typed;
    case 'b':
      return v.kind == K::enumeration && (v.text == "T" || v.text == "F");
  }
  return false;
}

void collect_refs(const StepValue& v, std::vector<long>& out) {
  if (v.kind == StepValue::Kind::ref) out.push_back(v.ref);
  for (const StepValue& item : v.items) collect_refs(item, out);
}

// Every problem found, one line each (empty: the file passes).
std::vector<std::string> strict_problems(const StepFileContent& content) {
  std::vector<std::string> problems = content.errors;
  std::set<std::string> global_ids;
  for (const auto& [id, e] : content.entities) {
    const std::string where = "#" + std::to_string(id) + " " + e.name + ": ";
    const auto schema = ifc4_subset().find(e.name);
    if (schema == ifc4_subset().end()) {
      problems.push_back(where + "not in the IFC4 subset");
      continue;
    }
    const std::string& kinds = schema->second;
    if (e.attributes.size() != kinds.size()) {
      problems.push_back(where + std::to_string(e.attributes.size()) + " attributes, IFC4 has " +
                         std::to_string(kinds.size()));
      continue;
    }
    for (size_t a = 0; a < kinds.size(); ++a) {
      if (!kind_fits(kinds[a], e.attributes[a]))
        problems.push_back(where + "attribute " + std::to_string(a + 1) + " is not of kind '" +
                           kinds[a] + "'");
      std::vector<long> refs;
      collect_refs(e.attributes[a], refs);
      for (long r : refs) {
        const auto target = content.entities.find(r);
        if (target == content.entities.end()) {
          problems.push_back(where + "#" + std::to_string(r) + " does not exist");
          continue;
        }
        const auto allowed = reference_targets().find({e.name, static_cast<int>(a)});
        if (allowed != reference_targets().end() && !allowed->second.count(target->second.name))
          problems.push_back(where + "attribute " + std::to_string(a + 1) + " points to " +
                             target->second.name);
      }
    }
    if (kinds[0] == 'g' && !global_ids.insert(e.attributes[0].text).second)
      problems.push_back(where + "GlobalId " + e.attributes[0].text + " repeats");
  }
  return problems;
}

StepFileContent strictly_read(const std::filesystem::path& path) {
  return testing::read_step_file(testing::file_bytes(path));
}

std::filesystem::path written_ifc(const Package& package, const std::string& test,
                                  const IfcAssemblyOptions& options = {}) {
  const auto dir = testing::fresh_temp_dir(test);
  write_assembly_ifc((dir / "assembly.ifc").string(), package, cutting_plan(package), options);
  return dir / "assembly.ifc";
}

// How often each element occurs in the related-objects list of relationships named `rel`.
std::map<long, int> related_counts(const StepFileContent& content, const std::string& rel,
                                   int attribute) {
  std::map<long, int> counts;
  for (const auto& [id, e] : content.entities)
    if (e.name == rel)
      for (const StepValue& item : e.attributes.at(attribute).items) ++counts[item.ref];
  return counts;
}

TEST(AssemblyIfcStrict, every_line_matches_the_ifc4_subset_and_every_reference_resolves) {
  const Package package = vault_package();
  const auto path = written_ifc(package, "assembly_ifc_strict");
  const StepFileContent content = strictly_read(path);
  const std::vector<std::string> problems = strict_problems(content);
  EXPECT_TRUE(problems.empty()) << problems.size() << " problems, first: " << problems.front();
  // IFC++'s ReaderSTEP, a second opinion: parameter counts and references by its own IFC4 classes.
  const nlohmann::json ifcpp = testing::read_ifc_with_ifcpp(path);
  ASSERT_FALSE(ifcpp.is_null());
  EXPECT_EQ(ifcpp["errors"].get<int>(), 0) << ifcpp["messages"].dump();
  EXPECT_EQ(ifcpp["warnings"].get<int>(), 0) << ifcpp["messages"].dump();
  EXPECT_EQ(ifcpp["entities"].get<size_t>(), content.entities.size());
  EXPECT_EQ(ifcpp["counts"]["IfcPlate"].get<size_t>(), package.panels.size());
  ASSERT_EQ(content.header_lines.size(), 3u);
  EXPECT_EQ(content.header_lines[2], "FILE_SCHEMA(('IFC4'));");
  // IfcElement.ContainedInStructure is SET [0:1] and IsTypedBy SET [0:1]: each element once.
  const auto contained = related_counts(content, "IFCRELCONTAINEDINSPATIALSTRUCTURE", 4);
  const auto typed = related_counts(content, "IFCRELDEFINESBYTYPE", 4);
  int elements = 0;
  for (const auto& [id, e] : content.entities) {
    if (e.name != "IFCPLATE" && e.name != "IFCMEMBER" && e.name != "IFCBUILDINGELEMENTPROXY")
      continue;
    ++elements;
    EXPECT_EQ(contained.count(id) ? contained.at(id) : 0, 1)
        << e.name << " " << e.attributes[2].text;
    EXPECT_EQ(typed.count(id) ? typed.at(id) : 0, 1) << e.name << " " << e.attributes[2].text;
  }
  EXPECT_EQ(elements, static_cast<int>(package.panels.size() + package.members.size() +
                                       package.nodes.size()));
  // A representation map belongs to one type at most (IfcRepresentationMap.RepresentsType [0:1]).
  std::map<long, int> map_owners;
  for (const auto& [id, e] : content.entities)
    if ((e.name == "IFCPLATETYPE" || e.name == "IFCMEMBERTYPE" ||
         e.name == "IFCBUILDINGELEMENTPROXYTYPE") &&
        e.attributes.at(6).kind == StepValue::Kind::list)
      for (const StepValue& map : e.attributes[6].items) ++map_owners[map.ref];
  for (const auto& [map, owners] : map_owners) EXPECT_EQ(owners, 1) << "#" << map;
}

TEST(AssemblyIfcStrict,
     the_strict_check_catches_a_dropped_attribute_a_misspelt_entity_and_a_dangling_reference) {
  // The check above could pass vacuously; break a written file three ways and expect three reports.
  const Package package = vault_package();
  std::string text = testing::file_bytes(written_ifc(package, "assembly_ifc_strict_broken"));
  const size_t plate = text.find("=IFCPLATE(");
  ASSERT_NE(plate, std::string::npos);
  text.replace(text.find(",.CURTAIN_PANEL.);", plate), 18, ");");  // 8 attributes instead of 9
  text.replace(text.find("=IFCMEMBER("), 11, "=IFCMEMBRE(");
  const size_t placement = text.find("=IFCLOCALPLACEMENT(#");
  text.replace(text.find(',', placement) - 1, 0, "9999999");  // PlacementRelTo → #…9999999
  const std::vector<std::string> problems = strict_problems(testing::read_step_file(text));
  EXPECT_EQ(problems.size(), 3u) << (problems.empty() ? "" : problems.front());
  // IFC++ sees all three too: the count, the unknown entity (whose references then dangle) and the
  // dangling placement.
  const auto broken = testing::fresh_temp_dir("assembly_ifc_strict_broken_file") / "broken.ifc";
  std::ofstream(broken, std::ios::binary) << text;
  const nlohmann::json ifcpp = testing::read_ifc_with_ifcpp(broken);
  ASSERT_FALSE(ifcpp.is_null());
  const std::string messages = ifcpp["messages"].dump();
  EXPECT_NE(messages.find("Wrong parameter count for entity IfcPlate"), std::string::npos)
      << messages;
  EXPECT_NE(messages.find("9999999"), std::string::npos) << messages;  // the dangling placement
  EXPECT_NE(messages.find("not found"), std::string::npos) << messages;
  EXPECT_EQ(ifcpp["entities"].get<size_t>(), testing::read_step_file(text).entities.size() - 1)
      << messages;
  for (const char* expected :
       {"8 attributes, IFC4 has 9", "IFCMEMBRE: not in the IFC4 subset", "9999999"})
    EXPECT_TRUE(std::any_of(problems.begin(), problems.end(), [&](const std::string& p) {
      return p.find(expected) != std::string::npos;
    })) << expected;
}

TEST(AssemblyIfcStrict, units_are_si_metres_and_project_names_round_trip_through_the_escapes) {
  Package package = vault_package({.units = LengthUnit::ft});
  package.job.project_name = "Dôme d'Été \\ 😀";
  const StepFileContent content =
      strictly_read(written_ifc(package, "assembly_ifc_units", {.site_name = "Quai 7 — Nord"}));
  EXPECT_TRUE(strict_problems(content).empty());
  std::set<std::string> units;
  for (const auto& [id, e] : content.entities) {
    if (e.name == "IFCPROJECT") {
      EXPECT_EQ(e.attributes[2].text, package.job.project_name);
    }
    if (e.name == "IFCSITE") {
      EXPECT_EQ(e.attributes[2].text, "Quai 7 — Nord");
    }
    if (e.name == "IFCSIUNIT")
      units.insert(e.attributes[1].text + " " +
                   (e.attributes[2].kind == StepValue::Kind::unset ? "" : e.attributes[2].text) +
                   " " + e.attributes[3].text);
  }
  // No prefix on the length unit: metres, though the model is in feet (converted on writing).
  EXPECT_EQ(units, (std::set<std::string>{"LENGTHUNIT  METRE", "AREAUNIT  SQUARE_METRE",
                                          "VOLUMEUNIT  CUBIC_METRE", "PLANEANGLEUNIT  RADIAN",
                                          "MASSUNIT KILO GRAM"}));
}

TEST(AssemblyIfcStrict, reruns_are_byte_identical_and_the_time_stamp_is_the_one_given) {
  const Package package = vault_package();
  const std::string first = testing::file_bytes(
      written_ifc(package, "assembly_ifc_rerun_a", {.timestamp_unix = 1700000000}));
  const std::string second = testing::file_bytes(
      written_ifc(package, "assembly_ifc_rerun_b", {.timestamp_unix = 1700000000}));
  ASSERT_FALSE(first.empty());
  EXPECT_TRUE(first == second);
  EXPECT_NE(first.find("FILE_NAME('assembly.ifc','2023-11-14T22:13:20',"), std::string::npos);
  EXPECT_NE(testing::file_bytes(written_ifc(package, "assembly_ifc_rerun_c"))
                .find("'1970-01-01T00:00:00'"),
            std::string::npos);
}

TEST(AssemblyIfcStrict, inconsistent_input_is_refused_and_nothing_is_written) {
  Package package = vault_package();
  const CuttingPlan plan = cutting_plan(package);
  const auto dir = testing::fresh_temp_dir("assembly_ifc_refused");
  Package duplicate = package;
  duplicate.panels[1].id = duplicate.panels[0].id;
  EXPECT_THROW(write_assembly_ifc((dir / "a.ifc").string(), duplicate, plan), InvalidInput);
  CuttingPlan short_plan = plan;
  short_plan.types.pop_back();
  EXPECT_THROW(write_assembly_ifc((dir / "a.ifc").string(), package, short_plan), InvalidInput);
  Package thin = package;
  thin.job.glass_thickness_mm = 0.0;
  EXPECT_THROW(write_assembly_ifc((dir / "a.ifc").string(), thin, plan), InvalidInput);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace tessella
