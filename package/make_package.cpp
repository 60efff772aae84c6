#include "package/make_package.h"

#include "fabricate/build_package.h"

namespace tessella {

MadePackage make_package(const RunFolder& run, const FabricationRecord& record) {
  MadePackage made;
  made.package = build_package(run.panelization, record.build);
  Package& package = made.package;
  package.run = run.info;
  made.layouts = package_layouts(package, record.cutting, record.key_plan);
  return made;
}

}  // namespace tessella
