#include "examples/examples.h"

#include "core/errors.h"
#include "examples/internal/shape_builders.h"
#include "examples/membrane.h"

namespace tessella {

const std::vector<ExampleShape>& example_shapes() {
  using namespace examples_internal;
  static const std::vector<ExampleShape> shapes = {
      {"dome", "hemispherical dome, 20 m span, 576 triangles (seed Fig. 11)", make_dome},
      {"barrel-vault", "semicircular barrel vault, 12 m span, 20 m long, 800 triangles", make_barrel_vault},
      {"membrane", "five-point tensile membrane form-found by force densities, 1,280 triangles (seed Fig. 16)",
       [] { return form_find_membrane({.rings = 16}).mesh; }},
      {"hypar", "hyperbolic-paraboloid shell on a 16 m square, 968 triangles", make_hypar},
      {"bump", "Gaussian bump, 200 random + 40 boundary points, Delaunay (seed Fig. 33)", make_bump},
      {"saddle", "saddle z = x² − y², 200 random + 40 boundary points, Delaunay (seed Fig. 33)", make_saddle},
      {"wavy", "wavy sheet sin·cos, 200 random + 40 boundary points, Delaunay (seed Fig. 33)", make_wavy},
      {"paraboloid", "paraboloid bowl, 200 random + 40 boundary points, Delaunay (seed Fig. 33)", make_paraboloid},
      {"torus", "closed torus, radii 5 m and 2 m, 2,496 triangles", make_torus},
      {"genus3", "closed triple torus (genus 3), CGAL Mesh_3 surface, ~2,490 triangles (seed Fig. 24)", make_genus3},
  };
  return shapes;
}

Mesh make_example(const std::string& name) {
  std::string known;
  for (const ExampleShape& shape : example_shapes()) {
    if (shape.name == name) return shape.make();
    known += (known.empty() ? "" : ", ") + shape.name;
  }
  throw InvalidInput("unknown example shape '" + name + "'; known shapes: " + known);
}

}  // namespace tessella
