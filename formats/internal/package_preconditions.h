#pragma once
#include <string_view>

#include "fabricate/package.h"

namespace tessella::internal {

/// Preconditions the writers check on a package they are handed (it may have been read from files
/// or built by hand): each throws InvalidInput("<writer>: …") naming the first record that fails.
void check_tolerance_positive(const Package& package, std::string_view writer);
/// Every panel's type indexes package.types.
void check_panel_types(const Package& package, std::string_view writer);
/// Every joint's nodes index the surface's vertices.
void check_joint_nodes(const Package& package, std::string_view writer);

}  // namespace tessella::internal
