#pragma once
#include <string>

#include "fabricate/package.h"

namespace tessella {

struct AssemblyOptions {
  bool gpu_instancing = false;   ///< one node per type with EXT_mesh_gpu_instancing (drops panel names)
  double far_from_origin_m = 1000.0;  ///< beyond this the model is moved to a project origin
};

/// Writes assembly.glb (docs/architecture.md §5.9): glTF 2.0 in metres, +Y up (root node `Facade` turns the Z-up
/// model by −90° about x). One mesh and one translucent double-sided material per panel type in
/// its drawing frame; one node per panel, named by its ID, placed by its rotation and translation
/// (back panels by rotation, never negative scale), with extras panel_id, type_id, face_mark (F/B), zone,
/// sequence, corners_mm, max_joint_dev, mesh_triangle (the surface.obj triangle). Site coordinates farther than `far_from_origin_m` are
/// shifted to a whole-metre project origin recorded in scene.extras. A second scene `Audit` holds
/// the surface with vertex colours of joint deviation / ε. Written atomically; deterministic bytes.
/// Throws InvalidInput when the package is inconsistent, IoError when writing fails.
void write_assembly_glb(const std::string& path, const Package& package,
                        const AssemblyOptions& options = {});

}  // namespace tessella
