#pragma once
#include <cstdint>
#include <string>

#include "fabricate/cutting_plan.h"
#include "fabricate/package.h"

namespace tessella {

struct IfcAssemblyOptions {
  std::string site_name = "Site";
  std::string building_name = "Building";
  std::string storey_name = "Roof";
  double member_width_mm = 60.0;        ///< rectangular member section, across the surface
  double member_depth_mm = 120.0;       ///< along the surface normal, hanging below the glass
  double glass_density_kg_m3 = 2500.0;  ///< for the panel weights of Qto_PlateBaseQuantities
  /// Beyond this the site's placement holds whole-metre survey coordinates near the model's middle
  /// and elements are placed relative to it (world coordinates unchanged).
  double far_from_origin_m = 1000.0;
  /// FILE_NAME time stamp, seconds since 1970 (UTC): the CLI passes SOURCE_DATE_EPOCH when set.
  /// Never the wall clock, so a rerun writes the same bytes.
  std::int64_t timestamp_unix = 0;
};

/// Writes assembly.ifc (docs/architecture.md §5.10; its contract is this comment): IFC4
/// (ISO 10303-21 text) in metres, whatever the package's units. IfcProject (job.project_name) /
/// IfcSite / IfcBuilding / IfcBuildingStorey; per panel type an IfcPlateType (.CURTAIN_PANEL.,
/// material Glass) whose representation map is the cut triangle of `plan` (the nominal one inset by
/// half the joint) extruded by job.glass_thickness_mm; per panel an IfcPlate named and tagged by
/// its ID, placed by its rotation and translation, the glass on the outward side of the surface (a
/// turned-over panel's map is shifted by −thickness along its local z), with Pset_PlateCommon,
/// Qto_PlateBaseQuantities (shared per type) and Tessella_Panel (IDs, FaceMark F/B, MeshTriangle, zone, sequence,
/// worst joint deviation, edge lengths); the zones as IfcGroup. Per member an IfcMember
/// (IfcMemberType per member_type, material Steel): a width × depth rectangle extruded from node_u
/// to node_v, top face on the surface, oriented by the mean normal of the panels at the edge; per
/// node a disc (IfcBuildingElementProxy, one IfcBuildingElementProxyType per valence). GlobalIds
/// from SHA-256 of project name, entity kind and ID (ifc_global_id). Survey coordinates beyond
/// far_from_origin_m go into the site's placement, elements relative to it. Written atomically;
/// deterministic bytes. Throws InvalidInput when the package is inconsistent (also: duplicate panel
/// IDs, a plan of other types), IoError when writing fails. Styles: glass in the type's colour
/// of assembly.glb, 40 % transparent; steel grey.
void write_assembly_ifc(const std::string& path, const Package& package, const CuttingPlan& plan,
                        const IfcAssemblyOptions& options = {});

}  // namespace tessella
