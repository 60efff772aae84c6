#include "formats/write_assembly_ifc.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "core/errors.h"
#include "core/units.h"
#include "io/atomic_output.h"
#include "formats/internal/export_colours.h"
#include "formats/internal/package_preconditions.h"
#include "formats/internal/site_origin.h"
#include "formats/internal/step_file.h"

namespace tessella {
namespace {

using internal::StepFile;
using internal::StepRef;

void check_package(const Package& package, const CuttingPlan& plan,
                   const IfcAssemblyOptions& options) {
  if (package.types.empty()) throw InvalidInput("assembly.ifc: package has no panel types");
  if (plan.types.size() != package.types.size())
    throw InvalidInput("assembly.ifc: the cutting plan has " + std::to_string(plan.types.size()) +
                       " types for the package's " + std::to_string(package.types.size()));
  if (!(package.job.glass_thickness_mm > 0.0))
    throw InvalidInput("assembly.ifc: glass_thickness_mm is not positive");
  if (!(options.member_width_mm > 0.0) || !(options.member_depth_mm > 0.0))
    throw InvalidInput("assembly.ifc: member_width_mm and member_depth_mm must be positive");
  internal::check_package_references(package, "assembly.ifc");
}

std::string shortest(double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

std::string iso_timestamp(std::int64_t unix_seconds) {
  const std::time_t t = static_cast<std::time_t>(unix_seconds);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  return text;
}

// A unit vector perpendicular to `axis`, as near `wanted` as possible.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& axis, const Eigen::Vector3d& wanted) {
  Eigen::Vector3d v = wanted - wanted.dot(axis) * axis;
  if (v.norm() < 1e-9) {
    const Eigen::Vector3d other =
        std::fabs(axis.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    v = other - other.dot(axis) * axis;
  }
  return v.normalized();
}

// The instances every part of the file refers to.
struct Shared {
  StepRef origin, z_axis, x_axis, down_axis, world, body;
  StepRef origin_2d, world_2d;
  StepRef storey, storey_placement;
  StepRef glass, steel, steel_style;
  std::vector<StepRef> elements;  // contained in the storey
};

class IfcWriter {
 public:
  IfcWriter(StepFile& file, const Package& package, const CuttingPlan& plan,
            const IfcAssemblyOptions& options)
      : f_(file),
        package_(package),
        plan_(plan),
        options_(options),
        m_(metres_per_unit(package.job.units)),
        site_origin_m_(internal::site_origin_m(package, options.far_from_origin_m)),
        thickness_m_(package.job.glass_thickness_mm / 1000.0) {
    global_ids_.reserve(
        4 * (package.panels.size() + package.members.size() + package.nodes.size()) + 64);
  }

  void write(const std::string& file_name) {
    header(file_name);
    representation_context();
    spatial_structure();
    materials();
    std::vector<std::vector<StepRef>> plates_of_type(package_.types.size());
    std::map<int, std::vector<StepRef>> plates_of_zone;
    std::vector<StepRef> plate_types;
    for (std::size_t t = 0; t < package_.types.size(); ++t)
      plate_type(static_cast<int>(t), plate_types);
    for (int p : by_sequence()) {
      const StepRef plate_ref = plate(package_.panels[p]);
      plates_of_type[package_.panels[p].type].push_back(plate_ref);
      plates_of_zone[package_.panels[p].zone].push_back(plate_ref);
    }
    for (std::size_t t = 0; t < package_.types.size(); ++t)
      if (!plates_of_type[t].empty())
        plate_occurrence_sets(static_cast<int>(t), plate_types[t], plates_of_type[t]);
    members();
    nodes();
    zones(plates_of_zone);
    f_.begin("IFCRELCONTAINEDINSPATIALSTRUCTURE", 6)
        .string(gid("IfcRelContainedInSpatialStructure", "storey"))
        .unset()
        .string("Roof elements")
        .unset()
        .refs(s_.elements)
        .ref(s_.storey)
        .end();
    f_.raw("ENDSEC;\nEND-ISO-10303-21;\n");
    f_.flush();
  }

 private:
  // A GlobalId from the project, the kind of entity and its ID: stable across reruns and across
  // edits that keep the IDs; unique in the file (checked), distinct between projects.
  std::string gid(std::string_view kind, std::string_view id) {
    std::string key = package_.job.project_name;
    key.append("\n").append(kind).append("\n").append(id);
    std::string global_id = internal::ifc_global_id(key);
    if (!global_ids_.insert(global_id).second)
      throw InvalidInput("assembly.ifc: two " + std::string(kind) + " share the ID '" +
                         std::string(id) + "'");
    return global_id;
  }

  StepRef point(const Eigen::Vector3d& p) {
    return f_.begin("IFCCARTESIANPOINT", 1).reals({p.x(), p.y(), p.z()}).end();
  }
  StepRef point_2d(double x, double y) {
    return f_.begin("IFCCARTESIANPOINT", 1).reals({x, y}).end();
  }
  StepRef direction(const Eigen::Vector3d& d) {
    return f_.begin("IFCDIRECTION", 1).reals({d.x(), d.y(), d.z()}).end();
  }
  StepRef axis_placement(StepRef location, StepRef axis, StepRef ref_direction) {
    return f_.begin("IFCAXIS2PLACEMENT3D", 3).ref(location).ref(axis).ref(ref_direction).end();
  }
  // An element's placement in the storey: local z = axis, local x = ref_direction, metres.
  StepRef local_placement(const Eigen::Vector3d& origin_m, const Eigen::Vector3d& axis,
                          const Eigen::Vector3d& x) {
    const StepRef location = point(origin_m - site_origin_m_);
    const StepRef z_ref = direction(axis), x_ref = direction(x);
    const StepRef placement = axis_placement(location, z_ref, x_ref);
    return f_.begin("IFCLOCALPLACEMENT", 2).ref(s_.storey_placement).ref(placement).end();
  }

  void header(const std::string& file_name) {
    const std::string tool = "tessella " + package_.job.tool_version;
    f_.raw(
        "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION(('ViewDefinition "
        "[DesignTransferView_V1.0]'),'2;1');\n");
    f_.raw("FILE_NAME(" + internal::step_string(file_name) + ",'" +
           iso_timestamp(options_.timestamp_unix) + "',(''),(''),'" + tool + "','" + tool +
           "','');\n");
    f_.raw("FILE_SCHEMA(('IFC4'));\nENDSEC;\nDATA;\n");
  }

  StepRef si_unit(std::string_view unit_type, std::string_view prefix, std::string_view name) {
    f_.begin("IFCSIUNIT", 4).derived().enumeration(unit_type);
    if (prefix.empty())
      f_.unset();
    else
      f_.enumeration(prefix);
    return f_.enumeration(name).end();
  }

  // The shared placements and directions, the geometric context (1e-5 m precision) and the units.
  void representation_context() {
    s_.origin = point({0, 0, 0});
    s_.z_axis = direction(Eigen::Vector3d::UnitZ());
    s_.x_axis = direction(Eigen::Vector3d::UnitX());
    s_.down_axis = direction(-Eigen::Vector3d::UnitZ());
    s_.world = axis_placement(s_.origin, s_.z_axis, s_.x_axis);
    s_.origin_2d = point_2d(0, 0);
    s_.world_2d = f_.begin("IFCAXIS2PLACEMENT2D", 2).ref(s_.origin_2d).unset().end();
    // 1e-5 m: far below every panel tolerance, far above the rounding of site coordinates.
    model_context_ = f_.begin("IFCGEOMETRICREPRESENTATIONCONTEXT", 6)
                         .unset()
                         .string("Model")
                         .integer(3)
                         .real(1e-5)
                         .ref(s_.world)
                         .unset()
                         .end();
    s_.body = f_.begin("IFCGEOMETRICREPRESENTATIONSUBCONTEXT", 10)
                  .string("Body")
                  .string("Model")
                  .derived()
                  .derived()
                  .derived()
                  .derived()
                  .ref(model_context_)
                  .unset()
                  .enumeration("MODEL_VIEW")
                  .unset()
                  .end();
    unit_assignment_ = units();
  }

  // Metres, square and cubic metres, radians, kilograms: IFC4's SI units, no conversion units.
  StepRef units() {
    const std::vector<StepRef> units = {
        si_unit("LENGTHUNIT", "", "METRE"), si_unit("AREAUNIT", "", "SQUARE_METRE"),
        si_unit("VOLUMEUNIT", "", "CUBIC_METRE"), si_unit("PLANEANGLEUNIT", "", "RADIAN"),
        si_unit("MASSUNIT", "KILO", "GRAM")};
    return f_.begin("IFCUNITASSIGNMENT", 1).refs(units).end();
  }

  // IfcProject / IfcSite / IfcBuilding / IfcBuildingStorey, nested by IfcRelAggregates.
  void spatial_structure() {
    const StepRef project = f_.begin("IFCPROJECT", 9)
                                .string(gid("IfcProject", "project"))
                                .unset()
                                .string(package_.job.project_name)
                                .unset(4)
                                .refs({model_context_})
                                .ref(unit_assignment_)
                                .end();
    // Site coordinates stay in the site's placement; elements are placed relative to it in small
    // numbers, as viewers that render in float32 need.
    const StepRef site_axes =
        site_origin_m_.isZero() ? s_.world : axis_placement(point(site_origin_m_), {}, {});
    const StepRef site_placement = f_.begin("IFCLOCALPLACEMENT", 2).unset().ref(site_axes).end();
    const StepRef site = begin_spatial_element("IFCSITE", 14, "IfcSite", "site", options_.site_name, site_placement)
                             .unset(5)
                             .end();
    const StepRef building_placement =
        f_.begin("IFCLOCALPLACEMENT", 2).ref(site_placement).ref(s_.world).end();
    const StepRef building = begin_spatial_element("IFCBUILDING", 12, "IfcBuilding", "building",
                                                   options_.building_name, building_placement)
                                 .unset(3)
                                 .end();
    s_.storey_placement =
        f_.begin("IFCLOCALPLACEMENT", 2).ref(building_placement).ref(s_.world).end();
    s_.storey = begin_spatial_element("IFCBUILDINGSTOREY", 10, "IfcBuildingStorey", "storey", options_.storey_name,
                                      s_.storey_placement)
                    .real(0.0)
                    .end();
    aggregate("project", project, site);
    aggregate("site", site, building);
    aggregate("building", building, s_.storey);
  }

  // The attributes IfcSite, IfcBuilding and IfcBuildingStorey share as IfcSpatialStructureElement,
  // GlobalId to CompositionType (ELEMENT); the caller writes the entity's own ones and ends it.
  StepFile& begin_spatial_element(std::string_view entity, int attribute_count, std::string_view kind,
                                  std::string_view key, std::string_view name, StepRef placement) {
    return f_.begin(entity, attribute_count)
        .string(gid(kind, key))
        .unset()
        .string(name)
        .unset(2)
        .ref(placement)
        .unset(2)
        .enumeration("ELEMENT");
  }

  void aggregate(std::string_view key, StepRef whole, StepRef part) {
    f_.begin("IFCRELAGGREGATES", 6)
        .string(gid("IfcRelAggregates", key))
        .unset(3)
        .ref(whole)
        .refs({part})
        .end();
  }

  void materials() {
    s_.glass = f_.begin("IFCMATERIAL", 3).string("Glass").unset().string("Glass").end();
    s_.steel = f_.begin("IFCMATERIAL", 3).string("Steel").unset().string("Steel").end();
    s_.steel_style = surface_style("Steel", {0.55, 0.57, 0.6}, 0.0, "METAL");
  }

  // A colour for viewers: glass in its type's colour (as assembly.glb and the report), 60 %
  // opaque; steel grey.
  StepRef surface_style(const std::string& name, const internal::Rgb& rgb, double transparency,
                        std::string_view reflectance) {
    const StepRef colour =
        f_.begin("IFCCOLOURRGB", 4).unset().real(rgb[0]).real(rgb[1]).real(rgb[2]).end();
    f_.begin("IFCSURFACESTYLERENDERING", 9).ref(colour).real(transparency);
    f_.unset(6);
    const StepRef rendering = f_.enumeration(reflectance).end();
    return f_.begin("IFCSURFACESTYLE", 3).string(name).enumeration("BOTH").refs({rendering}).end();
  }

  void style(StepRef item, StepRef surface_style) {
    f_.begin("IFCSTYLEDITEM", 3).ref(item).refs({surface_style}).unset().end();
  }

  // Properties whose values repeat over thousands of elements (a face mark, a zone, a type ID) are
  // written once per distinct value and shared (a pset's properties are references); unique
  // values (IDs, lengths) are written straight, sparing the lookup.
  enum class Sharing { unique, shared };
  template <class Value>
  StepRef property(std::string_view name, Sharing sharing, const Value& write_value) {
    f_.begin("IFCPROPERTYSINGLEVALUE", 4).string(name).unset();
    write_value();
    f_.unset();
    if (sharing == Sharing::unique) return f_.end();
    std::string key(f_.pending());
    const auto found = shared_properties_.find(key);
    if (found != shared_properties_.end()) {
      f_.discard();
      return found->second;
    }
    const StepRef ref = f_.end();
    shared_properties_.emplace(std::move(key), ref);
    return ref;
  }
  StepRef text_property(std::string_view name, std::string_view type, std::string_view text,
                        Sharing sharing = Sharing::shared) {
    return property(name, sharing, [&] { f_.typed_string(type, text); });
  }
  StepRef real_property(std::string_view name, std::string_view type, double value) {
    return property(name, Sharing::unique, [&] { f_.typed_real(type, value); });
  }
  StepRef integer_property(std::string_view name, long long value,
                           Sharing sharing = Sharing::shared) {
    return property(name, sharing, [&] { f_.typed_integer("IFCINTEGER", value); });
  }
  StepRef boolean_property(std::string_view name, bool value) {
    return property(name, Sharing::shared, [&] { f_.typed_boolean("IFCBOOLEAN", value); });
  }

  StepRef property_set(std::string_view kind, std::string_view id, std::string_view name,
                       const std::vector<StepRef>& properties) {
    return f_.begin("IFCPROPERTYSET", 5)
        .string(gid(std::string(kind) + " " + std::string(name), id))
        .unset()
        .string(name)
        .unset()
        .refs(properties)
        .end();
  }

  // An IfcRelationship from `objects` to one `target` (GlobalId from its kind and key; no owner
  // history, name or description): IfcRelDefinesByProperties, …ByType, IfcRelAssociatesMaterial.
  void relate(std::string_view entity, std::string_view kind, std::string_view key, const std::vector<StepRef>& objects,
              StepRef target) {
    f_.begin(entity, 6).string(gid(kind, key)).unset().unset().unset().refs(objects).ref(target).end();
  }

  void define_by_properties(std::string_view key, const std::vector<StepRef>& objects, StepRef definition) {
    relate("IFCRELDEFINESBYPROPERTIES", "IfcRelDefinesByProperties", key, objects, definition);
  }

  StepRef quantity(std::string_view entity, std::string_view name, double value) {
    return f_.begin(entity, 5).string(name).unset().unset().real(value).unset().end();
  }

  // `profile` swept along `direction` by `depth` metres, in the world frame.
  StepRef extruded_solid(StepRef profile, StepRef direction, double depth) {
    return f_.begin("IFCEXTRUDEDAREASOLID", 4).ref(profile).ref(s_.world).ref(direction).real(depth).end();
  }

  // The body representation of one item: a "SweptSolid" or a "MappedRepresentation".
  StepRef body(std::string_view kind, StepRef item) {
    return f_.begin("IFCSHAPEREPRESENTATION", 4).ref(s_.body).string("Body").string(kind).refs({item}).end();
  }

  StepRef product_shape(StepRef representation) {
    return f_.begin("IFCPRODUCTDEFINITIONSHAPE", 3).unset().unset().refs({representation}).end();
  }

  // A product shape that uses `map` with the map's origin at `origin` (in the product's placement).
  StepRef mapped_shape(StepRef map, StepRef origin) {
    const StepRef target =
        f_.begin("IFCCARTESIANTRANSFORMATIONOPERATOR3D", 5).unset().unset().ref(origin).unset().unset().end();
    const StepRef item = f_.begin("IFCMAPPEDITEM", 2).ref(map).ref(target).end();
    return product_shape(body("MappedRepresentation", item));
  }

  void define_by_type(std::string_view key, const std::vector<StepRef>& objects, StepRef type) {
    relate("IFCRELDEFINESBYTYPE", "IfcRelDefinesByType", key, objects, type);
  }

  void associate_material(std::string_view key, const std::vector<StepRef>& types, StepRef material) {
    relate("IFCRELASSOCIATESMATERIAL", "IfcRelAssociatesMaterial", key, types, material);
  }

  void plate_type(int t, std::vector<StepRef>& plate_types);
  std::array<StepRef, 2> hand_shapes(StepRef map);
  void plate_occurrence_sets(int t, StepRef type, const std::vector<StepRef>& plates);
  StepRef plate(const Panel& panel);
  StepRef building_element(std::string_view entity, std::string_view ifc_class, const std::string& id,
                           StepRef placement, StepRef shape, std::string_view predefined_type);
  StepRef member_type(const std::string& name);
  void members();
  void nodes();
  void node_types(const std::map<int, std::vector<StepRef>>& nodes_of_valence);
  void zones(const std::map<int, std::vector<StepRef>>& plates_of_zone);
  std::vector<int> by_sequence() const;
  Eigen::Vector3d node_position_m(int node) const { return package_.nodes[node].position * m_; }
  Eigen::Vector3d mean_normal(const std::vector<int>& panels) const;

  StepFile& f_;
  const Package& package_;
  const CuttingPlan& plan_;
  const IfcAssemblyOptions& options_;
  const double m_;                       // metres per model unit
  const Eigen::Vector3d site_origin_m_;  // the site's placement in the file's world frame
  const double thickness_m_;             // glass
  Shared s_;
  StepRef model_context_, unit_assignment_;
  std::unordered_set<std::string> global_ids_;
  std::unordered_map<std::string, StepRef> shared_properties_;
  std::vector<std::array<StepRef, 2>>
      shape_of_type_;  // per type: product shape of a front, a back panel
};

std::vector<int> IfcWriter::by_sequence() const {
  std::vector<int> order(package_.panels.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
    return package_.panels[x].sequence < package_.panels[y].sequence;
  });
  return order;
}

Eigen::Vector3d IfcWriter::mean_normal(const std::vector<int>& panels) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int p : panels) sum += package_.panels[p].normal;
  return sum.norm() > 1e-12 ? Eigen::Vector3d(sum.normalized()) : Eigen::Vector3d::UnitZ();
}

// The type's glass: the cut triangle (drawing frame, metres) extruded along +z by the thickness,
// as the type's representation map. A front panel's +z looks outward; a turned-over panel maps it
// shifted by −thickness, so every panel's glass lies on the outward side of the surface.
void IfcWriter::plate_type(int t, std::vector<StepRef>& plate_types) {
  const PanelType& type = package_.types[t];
  const CutTriangle& cut = plan_.types[t].cut;
  std::vector<StepRef> corners;
  for (const Eigen::Vector2d& c : cut.cut_mm)
    corners.push_back(point_2d(c.x() / 1000.0, c.y() / 1000.0));
  corners.push_back(corners.front());  // a closed polyline repeats its first point
  const StepRef outline = f_.begin("IFCPOLYLINE", 1).refs(corners).end();
  const StepRef profile = f_.begin("IFCARBITRARYCLOSEDPROFILEDEF", 3)
                              .enumeration("AREA")
                              .string(type.id)
                              .ref(outline)
                              .end();
  const StepRef solid = extruded_solid(profile, s_.z_axis, thickness_m_);
  style(solid, surface_style(type.id + " glass", internal::type_colour(t), 0.4, "GLASS"));
  const StepRef representation = body("SweptSolid", solid);  // written before the map that holds it
  const StepRef map = f_.begin("IFCREPRESENTATIONMAP", 2).ref(s_.world).ref(representation).end();

  const double mm2_to_m2 = 1e-6, area_m2 = type.area * m_ * m_;
  std::vector<StepRef> type_properties = {
      text_property("TypeId", "IFCIDENTIFIER", type.id),
      integer_property("Quantity", type.count),
      integer_property("FrontCount", type.front_count),
      integer_property("BackCount", type.back_count),
      real_property("Area", "IFCAREAMEASURE", area_m2),
      real_property("CutArea", "IFCAREAMEASURE", cut.cut_area_mm2 * mm2_to_m2),
      real_property("JointInset", "IFCLENGTHMEASURE", cut.inset_mm / 1000.0),
      real_property("TemplateDeviation", "IFCLENGTHMEASURE", type.template_deviation * m_)};
  for (int k = 0; k < 3; ++k)
    type_properties.push_back(real_property("EdgeLength" + std::to_string(k + 1),
                                            "IFCPOSITIVELENGTHMEASURE", type.edge_lengths[k] * m_));
  for (int k = 0; k < 3; ++k)
    type_properties.push_back(real_property("Angle" + std::to_string(k + 1), "IFCPLANEANGLEMEASURE",
                                            type.angles_deg[k] * M_PI / 180.0));
  const StepRef tessella_set =
      property_set("IfcPlateType", type.id, "Tessella_PanelType", type_properties);
  const StepRef common =
      property_set("IfcPlateType", type.id, "Pset_PlateCommon",
                   {text_property("Reference", "IFCIDENTIFIER", type.id),
                    boolean_property("IsExternal", true), boolean_property("LoadBearing", false)});
  plate_types.push_back(
      f_.begin("IFCPLATETYPE", 10)
          .string(gid("IfcPlateType", type.id))
          .unset()
          .string(type.id)
          .string("triangular glass panel, " + std::to_string(type.count) + " off")
          .unset()
          .refs({common, tessella_set})
          .refs({map})
          .string(type.id)
          .string("Glass panel")
          .enumeration("CURTAIN_PANEL")
          .end());

  shape_of_type_.push_back(hand_shapes(map));
}

// The product shapes of a type's front and turned-over panels: its map, the second shifted by
// −thickness along the local z.
std::array<StepRef, 2> IfcWriter::hand_shapes(StepRef map) {
  std::array<StepRef, 2> shapes;
  for (int hand = 0; hand < 2; ++hand)
    shapes[hand] = mapped_shape(map, hand == 0 ? s_.origin : point({0, 0, -thickness_m_}));
  return shapes;
}

// What all panels of a type share: Pset_PlateCommon and Qto_PlateBaseQuantities, one instance
// each related to all of them, and the type itself.
void IfcWriter::plate_occurrence_sets(int t, StepRef type, const std::vector<StepRef>& plates) {
  const PanelType& panel_type = package_.types[t];
  const CutTriangle& cut = plan_.types[t].cut;
  define_by_type(panel_type.id, plates, type);
  const StepRef common =
      property_set("IfcPlate", panel_type.id, "Pset_PlateCommon",
                   {text_property("Reference", "IFCIDENTIFIER", panel_type.id),
                    boolean_property("IsExternal", true), boolean_property("LoadBearing", false)});
  define_by_properties("Pset_PlateCommon " + panel_type.id, plates, common);
  double perimeter_m = 0.0;
  for (int k = 0; k < 3; ++k)
    perimeter_m += (cut.cut_mm[(k + 1) % 3] - cut.cut_mm[k]).norm() / 1000.0;
  const double area_m2 = cut.cut_area_mm2 * 1e-6, volume_m3 = area_m2 * thickness_m_;
  const std::vector<StepRef> quantities = {
      quantity("IFCQUANTITYLENGTH", "Width", thickness_m_),
      quantity("IFCQUANTITYLENGTH", "Perimeter", perimeter_m),
      quantity("IFCQUANTITYAREA", "GrossArea", area_m2),
      quantity("IFCQUANTITYVOLUME", "GrossVolume", volume_m3),
      quantity("IFCQUANTITYWEIGHT", "GrossWeight", volume_m3 * options_.glass_density_kg_m3)};
  const StepRef qto = f_.begin("IFCELEMENTQUANTITY", 6)
                          .string(gid("IfcElementQuantity", panel_type.id))
                          .unset()
                          .string("Qto_PlateBaseQuantities")
                          .unset()
                          .string("cut outline, tessella")
                          .refs(quantities)
                          .end();
  define_by_properties("Qto_PlateBaseQuantities " + panel_type.id, plates, qto);
  associate_material(panel_type.id, {type}, s_.glass);
}

// An IfcPlate or IfcMember (IfcBuildingElement's nine attributes): named and tagged by its ID, placed,
// shaped, listed among the storey's elements.
StepRef IfcWriter::building_element(std::string_view entity, std::string_view ifc_class, const std::string& id,
                                    StepRef placement, StepRef shape, std::string_view predefined_type) {
  const StepRef element = f_.begin(entity, 9)
                              .string(gid(ifc_class, id))
                              .unset()
                              .string(id)
                              .unset(2)
                              .ref(placement)
                              .ref(shape)
                              .string(id)
                              .enumeration(predefined_type)
                              .end();
  s_.elements.push_back(element);
  return element;
}

StepRef IfcWriter::plate(const Panel& panel) {
  const PanelType& type = package_.types[panel.type];
  const StepRef placement =
      local_placement(panel.translation * m_, panel.rotation.col(2), panel.rotation.col(0));
  const StepRef plate_ref = building_element("IFCPLATE", "IfcPlate", panel.id, placement,
                                             shape_of_type_[panel.type][panel.is_back], "CURTAIN_PANEL");
  std::string nodes;
  for (int k = 0; k < 3; ++k) nodes += (k ? ";" : "") + std::to_string(panel.nodes[k]);
  std::vector<StepRef> properties = {
      text_property("PanelId", "IFCIDENTIFIER", panel.id, Sharing::unique),
      text_property("TypeId", "IFCIDENTIFIER", type.id),
      integer_property("MeshTriangle", panel.face, Sharing::unique),
      text_property("FaceMark", "IFCLABEL", face_mark(panel)),
      integer_property("Zone", panel.zone),
      integer_property("Sequence", panel.sequence, Sharing::unique),
      real_property("MaxJointDeviation", "IFCLENGTHMEASURE", panel.max_joint_dev * m_),
      text_property("Nodes", "IFCLABEL", nodes, Sharing::unique)};
  // Edge k runs from corner k to corner k+1: the type's edge between the drawing corners they are
  // (l0 = c0c1, l1 = c1c2, l2 = c2c0), so panels of a type share the exact figures.
  for (int k = 0; k < 3; ++k) {
    const int a = panel.drawing_corner[k], b = panel.drawing_corner[(k + 1) % 3];
    const int edge = (a + b == 1) ? 0 : (a + b == 3) ? 1 : 2;
    properties.push_back(property("EdgeLength" + std::to_string(k + 1), Sharing::shared, [&] {
      f_.typed_real("IFCPOSITIVELENGTHMEASURE", type.edge_lengths[edge] * m_);
    }));
  }
  const StepRef set = property_set("IfcPlate", panel.id, "Tessella_Panel", properties);
  define_by_properties("Tessella_Panel " + panel.id, {plate_ref}, set);
  return plate_ref;
}

StepRef IfcWriter::member_type(const std::string& name) {
  const StepRef type = f_.begin("IFCMEMBERTYPE", 10)
                           .string(gid("IfcMemberType", name))
                           .unset()
                           .string(name)
                           .unset(4)
                           .string(name)
                           .string("Glazing bar")
                           .enumeration("MEMBER")
                           .end();
  associate_material("member type " + name, {type}, s_.steel);
  return type;
}

// Each member: the rectangle (depth along the local x = the outward mean normal of the panels at
// the edge, hanging below the surface; width along y) extruded along local z from node_u to node_v.
void IfcWriter::members() {
  if (package_.members.empty()) return;
  const double depth_m = options_.member_depth_mm / 1000.0,
               width_m = options_.member_width_mm / 1000.0;
  const StepRef centre = point_2d(-0.5 * depth_m, 0.0);
  const StepRef position = f_.begin("IFCAXIS2PLACEMENT2D", 2).ref(centre).unset().end();
  const std::string section =
      shortest(options_.member_width_mm) + "x" + shortest(options_.member_depth_mm) + "mm";
  const StepRef profile = f_.begin("IFCRECTANGLEPROFILEDEF", 5)
                              .enumeration("AREA")
                              .string(section)
                              .ref(position)
                              .real(depth_m)
                              .real(width_m)
                              .end();
  std::map<std::string, std::vector<StepRef>> members_of_type;
  for (const Member& member : package_.members) {
    const Eigen::Vector3d a = node_position_m(member.node_u), b = node_position_m(member.node_v);
    const double length_m = (b - a).norm();
    if (!(length_m > 0.0))
      throw InvalidInput("assembly.ifc: member " + member.id + " has zero length");
    const Eigen::Vector3d axis = (b - a) / length_m;
    std::vector<int> edge_panels;
    const std::vector<int>& at_u = package_.nodes[member.node_u].panels;
    for (int p : package_.nodes[member.node_v].panels)
      if (std::find(at_u.begin(), at_u.end(), p) != at_u.end()) edge_panels.push_back(p);
    const StepRef placement =
        local_placement(a, axis, perpendicular(axis, mean_normal(edge_panels)));
    const StepRef solid = extruded_solid(profile, s_.z_axis, length_m);
    style(solid, s_.steel_style);
    const StepRef shape = product_shape(body("SweptSolid", solid));
    const StepRef member_ref = building_element("IFCMEMBER", "IfcMember", member.id, placement, shape, "MEMBER");
    members_of_type[member.member_type].push_back(member_ref);
    const StepRef set = property_set(
        "IfcMember", member.id, "Tessella_Member",
        {text_property("MemberId", "IFCIDENTIFIER", member.id, Sharing::unique),
         text_property("MemberType", "IFCIDENTIFIER", member.member_type),
         integer_property("NodeU", member.node_u, Sharing::unique),
         integer_property("NodeV", member.node_v, Sharing::unique),
         real_property("Length", "IFCPOSITIVELENGTHMEASURE", member.length * m_),
         real_property("DihedralAngle", "IFCPLANEANGLEMEASURE", member.dihedral_deg * M_PI / 180.0),
         boolean_property("IsBoundary", member.is_boundary)});
    define_by_properties("Tessella_Member " + member.id, {member_ref}, set);
  }
  for (const auto& [name, related] : members_of_type) {
    const StepRef type = member_type(name);
    define_by_type("member type " + name, related, type);
  }
}

// Each node: a disc of radius member_width_mm and height member_depth_mm under the surface,
// its axis the mean normal of the panels around; one type per valence (node castings differ by
// the number of members they take).
void IfcWriter::nodes() {
  if (package_.nodes.empty()) return;
  const double radius_m = options_.member_width_mm / 1000.0,
               depth_m = options_.member_depth_mm / 1000.0;
  const StepRef disc = f_.begin("IFCCIRCLEPROFILEDEF", 4)
                           .enumeration("AREA")
                           .string("node disc")
                           .ref(s_.world_2d)
                           .real(radius_m)
                           .end();
  const StepRef solid = extruded_solid(disc, s_.down_axis, depth_m);
  style(solid, s_.steel_style);
  const StepRef representation = body("SweptSolid", solid);  // written before the map that holds it
  const StepRef map = f_.begin("IFCREPRESENTATIONMAP", 2).ref(s_.world).ref(representation).end();
  const StepRef shape = mapped_shape(map, s_.origin);
  std::map<int, std::vector<StepRef>> nodes_of_valence;
  for (const Node& node : package_.nodes) {
    const std::string name = "N" + std::to_string(node.index);
    const Eigen::Vector3d axis = mean_normal(node.panels);
    const StepRef placement =
        local_placement(node.position * m_, axis, perpendicular(axis, Eigen::Vector3d::UnitX()));
    const StepRef proxy = f_.begin("IFCBUILDINGELEMENTPROXY", 9)
                              .string(gid("IfcBuildingElementProxy", name))
                              .unset()
                              .string(name)
                              .unset()
                              .string("Node")
                              .ref(placement)
                              .ref(shape)
                              .string(std::to_string(node.index))
                              .enumeration("USERDEFINED")
                              .end();
    s_.elements.push_back(proxy);
    nodes_of_valence[node.valence].push_back(proxy);
    const StepRef set =
        property_set("IfcBuildingElementProxy", name, "Tessella_Node",
                     {integer_property("NodeIndex", node.index, Sharing::unique),
                      integer_property("Valence", node.valence),
                      integer_property("Panels", static_cast<long long>(node.panels.size())),
                      boolean_property("IsBoundary", node.is_boundary)});
    define_by_properties("Tessella_Node " + name, {proxy}, set);
  }
  // The disc's map serves every node; a map may belong to one type at most, so the types have none.
  node_types(nodes_of_valence);
}

// One IfcBuildingElementProxyType per valence (material Steel).
void IfcWriter::node_types(const std::map<int, std::vector<StepRef>>& nodes_of_valence) {
  std::vector<StepRef> types;
  for (const auto& [valence, related] : nodes_of_valence) {
    const std::string name = "V" + std::to_string(valence);
    const StepRef type = f_.begin("IFCBUILDINGELEMENTPROXYTYPE", 10)
                             .string(gid("IfcBuildingElementProxyType", name))
                             .unset()
                             .string(name)
                             .string("node taking " + std::to_string(valence) + " members")
                             .unset(3)
                             .string(name)
                             .string("Node")
                             .enumeration("USERDEFINED")
                             .end();
    define_by_type("node type " + name, related, type);
    types.push_back(type);
  }
  associate_material("node types", types, s_.steel);
}

void IfcWriter::zones(const std::map<int, std::vector<StepRef>>& plates_of_zone) {
  for (const auto& [zone, plates] : plates_of_zone) {
    const std::string name = "Zone " + std::to_string(zone);
    const StepRef group =
        f_.begin("IFCGROUP", 5)
            .string(gid("IfcGroup", name))
            .unset()
            .string(name)
            .string("installation zone: breadth-first layer from the support boundary")
            .string("Installation zone")
            .end();
    f_.begin("IFCRELASSIGNSTOGROUP", 7)
        .string(gid("IfcRelAssignsToGroup", name))
        .unset(3)
        .refs(plates)
        .enumeration("PRODUCT")
        .ref(group)
        .end();
  }
}

}  // namespace

void write_assembly_ifc(const std::string& path, const Package& package, const CuttingPlan& plan,
                        const IfcAssemblyOptions& options) {
  check_package(package, plan, options);
  const std::string file_name = std::filesystem::path(path).filename().string();
  write_file_atomically(path, [&](std::ostream& out) {
    StepFile file(out);
    IfcWriter(file, package, plan, options).write(file_name);
  });
}

}  // namespace tessella
