#include "package/make_package.h"

#include "fabricate/build_package.h"

namespace tessella {

MadePackage make_package(const RunFolder& run, const FabricationRecord& record) {
  MadePackage made;
  made.package = build_package(run.panelization, record.build);
  Package& package = made.package;
  package.vertex_surface_dev = run.info.vertex_surface_dev;
  package.sweep = run.info.sweep;
  package.open_seam_edges = run.info.open_seam_edges;
  package.input_warnings = run.info.input_warnings;
  package.history = run.info.history;
  package.result_iteration = run.info.result_iteration;
  package.design_classes = run.info.design_classes;
  package.start_classes = run.info.start_classes;
  package.max_types = run.info.max_types;
  package.max_iterations = run.info.max_iterations;
  package.layout = run.info.layout;
  made.layouts = package_layouts(package, record.cutting, record.key_plan);
  return made;
}

}  // namespace tessella
