#pragma once
#include <vector>

namespace tessella {

/// How much of a panelization repeats (issue 27): what a fabricator saves on is panels that share a
/// type with another panel, which the type count alone does not show (100 types may be 90 pairs
/// and 10 one-offs, or 1 type of 900 and 99 one-offs).
struct RepeatShare {
  int types_repeated = 0;     ///< types with two or more panels
  int unique_panels = 0;      ///< panels alone in their type, custom panels included
  double repeat_share = 0.0;  ///< share of panels in a type of two or more, 0..1 (0: no panels)
};

/// The repeat figures of panels whose types are `type_of_face` (#F, indices into type_count
/// types, as Panelization::type_of_face and Panel::type give them). A custom panel is a type of its
/// own there (place_panels), so it counts as unique; a type without panels counts as neither.
/// Throws InvalidInput for type_count < 0 or an index outside [0, type_count).
RepeatShare repeat_share(const std::vector<int>& type_of_face, int type_count);

}  // namespace tessella
