#pragma once
#include "core/units.h"
#include "fabricate/package.h"
#include "optimize/panelization.h"

namespace tessella {

/// The fabrication package of docs/design.md §8 as plain data: types reordered and named (order_types),
/// panels numbered along the installation sequence (number_panels) and placed (place_panel), the
/// joint audit (audit_joints), nodes and members (build_nodes_and_members). Package::panelization
/// is the input with its types permuted into T01 … order (type_of_face renumbered to match); panels
/// stay in face order. Throws InvalidInput when sizes disagree, a type index is out of range, or a
/// panel is turned over while allow_mirror is false. PackageOptions (fabricate/package.h) are kept in
/// Package::options.
Package build_package(const Panelization& panelization, const PackageOptions& options);

}  // namespace tessella
