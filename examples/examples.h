#pragma once
#include <functional>
#include <string>
#include <vector>

#include "core/mesh.h"

namespace tessella {

/// A built-in example shape, generated in code, in metres, Z up, faces oriented outward/upward.
struct ExampleShape {
  std::string name;         ///< "dome", "barrel-vault", "membrane", …
  std::string description;  ///< one line for `tessella example --list`
  std::function<Mesh()> make;
};

/// Every built-in shape, in a fixed order. Each `make` is deterministic (fixed seeds).
const std::vector<ExampleShape>& example_shapes();

/// The shape called `name`; throws InvalidInput naming the known shapes when there is none.
Mesh make_example(const std::string& name);

/// Another draw of an algebraic patch (bump, saddle, wavy, paraboloid) sampled as the seed samples
/// them (Chapter IV §H: 40 boundary points evenly spaced, 200 interior points uniformly at random,
/// Delaunay), with generator seed `seed`; seed 20110901 is the built-in example. Throws
/// InvalidInput for another name.
Mesh algebraic_patch_draw(const std::string& name, unsigned seed);

}  // namespace tessella
