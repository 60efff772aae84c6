#include "formats/write_assembly_glb.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>

#include <Eigen/Geometry>
#include <tiny_gltf.h>

#include "core/errors.h"
#include "core/units.h"
#include "formats/atomic_output.h"
#include "formats/internal/export_colours.h"

namespace tessella {
namespace {

using tinygltf::Value;

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
constexpr int kUnsignedInt = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;

Value number_array(const std::vector<double>& values) {
  Value::Array array;
  for (double v : values) array.emplace_back(v);
  return Value(std::move(array));
}

Value text(const std::string& s) { return Value(s); }

// The root nodes turn the Z-up model into glTF's Y-up frame: −90° about x, as [x, y, z, w].
std::vector<double> z_up_to_y_up() { return {-std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)}; }

// Appends typed arrays to the single binary buffer, one buffer view per accessor, every view
// starting on a 4-byte boundary.
class BufferBuilder {
 public:
  explicit BufferBuilder(tinygltf::Model& model) : model_(model) {
    model_.buffers.emplace_back();
  }

  // `components` per element (1 = SCALAR … 4 = VEC4); `target` 0 for data that is no vertex or
  // index data (instancing attributes). POSITION needs min and max (glTF 2.0 §5.1.1).
  int add_floats(const std::vector<float>& values, int components, int target, bool with_bounds) {
    const int view = add_view(values.data(), values.size() * sizeof(float), target);
    tinygltf::Accessor accessor;
    accessor.bufferView = view;
    accessor.componentType = kFloat;
    accessor.count = values.size() / components;
    accessor.type = components == 1 ? TINYGLTF_TYPE_SCALAR
                  : components == 2 ? TINYGLTF_TYPE_VEC2
                  : components == 3 ? TINYGLTF_TYPE_VEC3
                                    : TINYGLTF_TYPE_VEC4;
    if (with_bounds) {
      accessor.minValues.assign(components, std::numeric_limits<double>::infinity());
      accessor.maxValues.assign(components, -std::numeric_limits<double>::infinity());
      for (size_t i = 0; i < values.size(); ++i) {
        const int c = static_cast<int>(i % components);
        accessor.minValues[c] = std::min(accessor.minValues[c], static_cast<double>(values[i]));
        accessor.maxValues[c] = std::max(accessor.maxValues[c], static_cast<double>(values[i]));
      }
    }
    model_.accessors.push_back(std::move(accessor));
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  int add_indices(const std::vector<std::uint32_t>& indices) {
    const int view = add_view(indices.data(), indices.size() * sizeof(std::uint32_t),
                              TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    tinygltf::Accessor accessor;
    accessor.bufferView = view;
    accessor.componentType = kUnsignedInt;
    accessor.count = indices.size();
    accessor.type = TINYGLTF_TYPE_SCALAR;
    model_.accessors.push_back(std::move(accessor));
    return static_cast<int>(model_.accessors.size()) - 1;
  }

 private:
  int add_view(const void* bytes, size_t length, int target) {
    std::vector<unsigned char>& data = model_.buffers[0].data;
    data.resize((data.size() + 3) / 4 * 4, 0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = length;
    view.target = target;
    const auto* first = static_cast<const unsigned char*>(bytes);
    data.insert(data.end(), first, first + length);
    model_.bufferViews.push_back(std::move(view));
    return static_cast<int>(model_.bufferViews.size()) - 1;
  }

  tinygltf::Model& model_;
};

void check_package(const Package& package) {
  const long faces = package.panelization.surface.F.rows();
  if (package.types.empty()) throw InvalidInput("assembly: package has no panel types");
  if (static_cast<long>(package.panels.size()) != faces)
    throw InvalidInput("assembly: package has " + std::to_string(package.panels.size()) +
                       " panels for " + std::to_string(faces) + " surface faces");
  if (!(package.audit.tolerance_absolute > 0.0))
    throw InvalidInput("assembly: package tolerance is not positive");
  for (const Panel& panel : package.panels) {
    if (panel.type < 0 || panel.type >= static_cast<int>(package.types.size()))
      throw InvalidInput("assembly: panel " + panel.id + " has type index " +
                         std::to_string(panel.type) + " out of range");
    if (!(panel.quaternion_wxyz.norm() > 0.5))
      throw InvalidInput("assembly: panel " + panel.id + " has no rotation quaternion");
  }
  const long vertices = package.panelization.surface.V.rows();
  for (const Joint& joint : package.joints)
    if (joint.node_u < 0 || joint.node_u >= vertices || joint.node_v < 0 || joint.node_v >= vertices)
      throw InvalidInput("assembly: joint " + joint.id + " has a node out of range");
}

// Whole metres near the middle of the model when it lies far from the origin (site coordinates),
// so float32 vertex data and viewers keep sub-millimetre precision.
Eigen::Vector3d project_origin_m(const Package& package, double metres_per_unit,
                                 double far_from_origin_m) {
  const Eigen::MatrixX3d& V = package.panelization.surface.V;
  if (V.rows() == 0) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d lo = V.colwise().minCoeff().transpose() * metres_per_unit;
  const Eigen::Vector3d hi = V.colwise().maxCoeff().transpose() * metres_per_unit;
  if (std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff()) <= far_from_origin_m)
    return Eigen::Vector3d::Zero();
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  return {std::round(centre.x()), std::round(centre.y()), std::round(centre.z())};
}

int add_type_mesh(tinygltf::Model& model, BufferBuilder& buffer, const PanelType& type,
                  int material, double metres_per_unit) {
  const Eigen::Matrix3d corners = canonical_corners(type.shape) * metres_per_unit;
  std::vector<float> positions;
  std::vector<float> normals;
  for (int k = 0; k < 3; ++k) {
    for (int c = 0; c < 3; ++c) positions.push_back(static_cast<float>(corners(k, c)));
    normals.insert(normals.end(), {0.0f, 0.0f, 1.0f});  // the front face looks along +z
  }
  tinygltf::Primitive primitive;
  primitive.attributes["POSITION"] = buffer.add_floats(positions, 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
  primitive.attributes["NORMAL"] = buffer.add_floats(normals, 3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  primitive.material = material;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.name = type.id;
  mesh.primitives.push_back(std::move(primitive));
  model.meshes.push_back(std::move(mesh));
  return static_cast<int>(model.meshes.size()) - 1;
}

int add_glass_material(tinygltf::Model& model, const PanelType& type, int type_index) {
  const internal::Rgb rgb = internal::srgb_to_linear(internal::type_colour(type_index));
  tinygltf::Material material;
  material.name = type.id + " glass";
  material.pbrMetallicRoughness.baseColorFactor = {rgb[0], rgb[1], rgb[2], 0.6};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.1;
  material.alphaMode = "BLEND";
  material.doubleSided = true;  // back panels show their back face to the viewer
  model.materials.push_back(std::move(material));
  return static_cast<int>(model.materials.size()) - 1;
}

std::vector<double> rotation_xyzw(const Panel& panel) {
  const Eigen::Vector4d q = panel.quaternion_wxyz.normalized();
  return {q[1], q[2], q[3], q[0]};
}

Value panel_extras(const Panel& panel, const PanelType& type, double mm_per_unit) {
  Value::Array corners;
  for (int k = 0; k < 3; ++k)
    corners.push_back(number_array({panel.corners(k, 0) * mm_per_unit,
                                    panel.corners(k, 1) * mm_per_unit,
                                    panel.corners(k, 2) * mm_per_unit}));
  Value::Object extras;
  extras["panel_id"] = text(panel.id);
  extras["type_id"] = text(type.id);
  extras["hand"] = text(panel.is_back ? "back" : "front");
  extras["zone"] = Value(panel.zone);
  extras["sequence"] = Value(panel.sequence);
  extras["face"] = Value(panel.face);
  extras["corners_mm"] = Value(std::move(corners));
  extras["max_joint_dev"] = Value(panel.max_joint_dev);
  extras["max_joint_dev_mm"] = Value(panel.max_joint_dev * mm_per_unit);
  return Value(std::move(extras));
}

// Per-vertex deviation ratio for the audit surface: the worst joint end at the vertex (dev_u at
// node_u, dev_v at node_v) over ε, so the colour shows where the corners fail to meet.
std::vector<double> vertex_deviation_ratio(const Package& package) {
  std::vector<double> ratio(package.panelization.surface.V.rows(), 0.0);
  const double epsilon = package.audit.tolerance_absolute;
  for (const Joint& joint : package.joints) {
    ratio[joint.node_u] = std::max(ratio[joint.node_u], joint.dev_u / epsilon);
    ratio[joint.node_v] = std::max(ratio[joint.node_v], joint.dev_v / epsilon);
  }
  return ratio;
}

int add_audit_mesh(tinygltf::Model& model, BufferBuilder& buffer, const Package& package,
                   double metres_per_unit, const Eigen::Vector3d& origin_m) {
  const Mesh& surface = package.panelization.surface;
  Eigen::MatrixX3d vertex_normals = Eigen::MatrixX3d::Zero(surface.V.rows(), 3);
  for (int f = 0; f < surface.F.rows(); ++f) {
    const Eigen::Matrix3d c = face_corners(surface, f);
    const Eigen::RowVector3d area_normal =
        (c.row(1) - c.row(0)).cross(c.row(2) - c.row(0));  // |·| = twice the area: area weights
    for (int k = 0; k < 3; ++k) vertex_normals.row(surface.F(f, k)) += area_normal;
  }
  const std::vector<double> ratio = vertex_deviation_ratio(package);
  std::vector<float> positions, normals, colours;
  for (int v = 0; v < surface.V.rows(); ++v) {
    const Eigen::Vector3d p = surface.V.row(v).transpose() * metres_per_unit - origin_m;
    Eigen::Vector3d n = vertex_normals.row(v).transpose();
    n = n.norm() > 0.0 ? n.normalized() : Eigen::Vector3d::UnitZ();
    const internal::Rgb rgb = internal::srgb_to_linear(internal::deviation_colour(ratio[v]));
    for (int c = 0; c < 3; ++c) {
      positions.push_back(static_cast<float>(p[c]));
      normals.push_back(static_cast<float>(n[c]));
      colours.push_back(static_cast<float>(rgb[c]));
    }
  }
  std::vector<std::uint32_t> indices;
  for (int f = 0; f < surface.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) indices.push_back(static_cast<std::uint32_t>(surface.F(f, k)));

  tinygltf::Material material;
  material.name = "Audit joint deviation";
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.9;
  material.doubleSided = true;
  model.materials.push_back(std::move(material));

  tinygltf::Primitive primitive;
  primitive.attributes["POSITION"] = buffer.add_floats(positions, 3, TINYGLTF_TARGET_ARRAY_BUFFER, true);
  primitive.attributes["NORMAL"] = buffer.add_floats(normals, 3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  primitive.attributes["COLOR_0"] = buffer.add_floats(colours, 3, TINYGLTF_TARGET_ARRAY_BUFFER, false);
  primitive.indices = buffer.add_indices(indices);
  primitive.material = static_cast<int>(model.materials.size()) - 1;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.name = "Audit surface";
  mesh.primitives.push_back(std::move(primitive));
  model.meshes.push_back(std::move(mesh));
  return static_cast<int>(model.meshes.size()) - 1;
}

int add_node(tinygltf::Model& model, tinygltf::Node node) {
  model.nodes.push_back(std::move(node));
  return static_cast<int>(model.nodes.size()) - 1;
}

tinygltf::Model build_model(const Package& package, const AssemblyOptions& options) {
  const double metres_per_unit = tessella::metres_per_unit(package.job.units);
  const double mm_per_unit = 1000.0 * metres_per_unit;
  const Eigen::Vector3d origin_m =
      project_origin_m(package, metres_per_unit, options.far_from_origin_m);

  tinygltf::Model model;
  BufferBuilder buffer(model);
  model.asset.version = "2.0";
  model.asset.generator = "tessella " + package.job.tool_version;
  {
    Value::Object extras;
    extras["units"] = text("m");
    extras["up_axis"] = text("Y");
    extras["source_units"] = text(unit_name(package.job.units));
    extras["source_up_axis"] = text("Z");
    extras["project"] = text(package.job.project_name);
    extras["input_sha256"] = text(package.job.input_sha256);
    extras["tolerance_mm"] = Value(package.audit.tolerance_absolute * mm_per_unit);
    extras["corners_mm"] = text("panel corners in source (site) coordinates, Z up, millimetres");
    extras["max_joint_dev"] = text("in source units; max_joint_dev_mm in millimetres");
    model.asset.extras = Value(std::move(extras));
  }

  // Panels of a type in installation order: the node order of the file.
  std::vector<int> by_sequence(package.panels.size());
  for (size_t i = 0; i < by_sequence.size(); ++i) by_sequence[i] = static_cast<int>(i);
  std::stable_sort(by_sequence.begin(), by_sequence.end(), [&](int a, int b) {
    return package.panels[a].sequence < package.panels[b].sequence;
  });
  std::vector<int> panel_count(package.types.size(), 0);
  for (const Panel& panel : package.panels) ++panel_count[panel.type];

  std::vector<int> mesh_of_type(package.types.size(), -1);  // types without panels get none
  for (size_t t = 0; t < package.types.size(); ++t) {
    if (panel_count[t] == 0) continue;
    const int material = add_glass_material(model, package.types[t], static_cast<int>(t));
    mesh_of_type[t] = add_type_mesh(model, buffer, package.types[t], material, metres_per_unit);
  }

  std::vector<int> facade_children;
  if (!options.gpu_instancing) {
    for (int p : by_sequence) {
      const Panel& panel = package.panels[p];
      tinygltf::Node node;
      node.name = panel.id;
      node.mesh = mesh_of_type[panel.type];
      node.rotation = rotation_xyzw(panel);
      const Eigen::Vector3d t = panel.translation * metres_per_unit - origin_m;
      node.translation = {t.x(), t.y(), t.z()};
      node.extras = panel_extras(panel, package.types[panel.type], mm_per_unit);
      facade_children.push_back(add_node(model, std::move(node)));
    }
  } else {
    model.extensionsUsed.push_back("EXT_mesh_gpu_instancing");
    for (size_t t = 0; t < package.types.size(); ++t) {
      if (mesh_of_type[t] < 0) continue;
      std::vector<float> translations, rotations;
      Value::Array panel_ids;
      for (int p : by_sequence) {
        const Panel& panel = package.panels[p];
        if (panel.type != static_cast<int>(t)) continue;
        const Eigen::Vector3d position = panel.translation * metres_per_unit - origin_m;
        for (int c = 0; c < 3; ++c) translations.push_back(static_cast<float>(position[c]));
        for (double q : rotation_xyzw(panel)) rotations.push_back(static_cast<float>(q));
        panel_ids.push_back(text(panel.id));
      }
      Value::Object attributes;
      attributes["TRANSLATION"] = Value(buffer.add_floats(translations, 3, 0, false));
      attributes["ROTATION"] = Value(buffer.add_floats(rotations, 4, 0, false));
      Value::Object instancing;
      instancing["attributes"] = Value(std::move(attributes));
      tinygltf::Node node;
      node.name = package.types[t].id;
      node.mesh = mesh_of_type[t];
      node.extensions["EXT_mesh_gpu_instancing"] = Value(std::move(instancing));
      Value::Object extras;
      extras["type_id"] = text(package.types[t].id);
      extras["count"] = Value(static_cast<int>(panel_ids.size()));
      extras["panel_ids"] = Value(std::move(panel_ids));
      node.extras = Value(std::move(extras));
      facade_children.push_back(add_node(model, std::move(node)));
    }
  }

  tinygltf::Node facade;
  facade.name = "Facade";
  facade.rotation = z_up_to_y_up();
  facade.children = facade_children;
  const int facade_node = add_node(model, std::move(facade));

  tinygltf::Node surface;
  surface.name = "Audit surface";
  surface.mesh = add_audit_mesh(model, buffer, package, metres_per_unit, origin_m);
  const int surface_node = add_node(model, std::move(surface));
  tinygltf::Node audit;
  audit.name = "Audit";
  audit.rotation = z_up_to_y_up();
  audit.children = {surface_node};
  {
    Value::Object extras;
    extras["hidden"] = Value(true);
    extras["colour_scale"] =
        text("vertex colour = worst joint-end deviation at the vertex / tolerance: "
             "blue 0, green 0.5, red 1 and above");
    extras["tolerance_mm"] = Value(package.audit.tolerance_absolute * mm_per_unit);
    audit.extras = Value(std::move(extras));
  }
  const int audit_node = add_node(model, std::move(audit));

  Value::Object origin_extras;
  origin_extras["project_origin_m"] = number_array({origin_m.x(), origin_m.y(), origin_m.z()});
  origin_extras["project_origin_applied"] = Value(origin_m.norm() > 0.0);
  origin_extras["project_origin_frame"] =
      text("source axes (Z up), metres; site position = node translation + project_origin_m");
  tinygltf::Scene facade_scene;
  facade_scene.name = "Facade";
  facade_scene.nodes = {facade_node};
  facade_scene.extras = Value(origin_extras);
  tinygltf::Scene audit_scene;
  audit_scene.name = "Audit";
  audit_scene.nodes = {audit_node};
  audit_scene.extras = Value(origin_extras);
  model.scenes = {std::move(facade_scene), std::move(audit_scene)};
  model.defaultScene = 0;

  model.buffers[0].data.resize((model.buffers[0].data.size() + 3) / 4 * 4, 0);
  return model;
}

}  // namespace

void write_assembly_glb(const std::string& path, const Package& package,
                        const AssemblyOptions& options) {
  check_package(package);
  const tinygltf::Model model = build_model(package, options);
  std::ostringstream bytes(std::ios::out | std::ios::binary);
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, bytes, false, true))
    throw IoError(path + ": cannot serialise the glTF model");
  const std::string content = bytes.str();
  write_file_atomically(
      path, [&](std::ostream& out) { out.write(content.data(), static_cast<std::streamsize>(content.size())); },
      true);
}

}  // namespace tessella
