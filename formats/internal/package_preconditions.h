#pragma once
#include <string_view>

#include "fabricate/package.h"

namespace tessella::internal {

/// Preconditions the writers check on a package they are handed (it may have been read from files
/// or built by hand): each throws InvalidInput("<writer>: …") naming the first record that fails.
void check_tolerance_positive(const Package& package, std::string_view writer);
/// Every index one record holds into another is in range: panel → type and neighbours, joint →
/// panels and surface vertices, member → nodes, node → panels and members. One check for every
/// writer, so that no writer indexes past a table another one would have refused.
void check_package_references(const Package& package, std::string_view writer);

}  // namespace tessella::internal
