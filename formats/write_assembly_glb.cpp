#include "formats/write_assembly_glb.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/errors.h"
#include "core/units.h"
#include "io/atomic_output.h"
#include "formats/internal/export_colours.h"
#include "formats/internal/json_writer.h"
#include "formats/internal/package_preconditions.h"
#include "formats/internal/site_origin.h"

namespace tessella {
namespace {

// The GLB is written directly (glTF 2.0 §4.4): the binary chunk assembled in one buffer, the JSON
// chunk streamed twice from the package, once to count its bytes for the headers and once to
// write it. A 1M-panel assembly has a million nodes with extras; a JSON document tree of them
// took gigabytes.
constexpr int kFloat = 5126;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;

void check_package(const Package& package) {
  const long faces = package.panelization.surface.F.rows();
  if (package.types.empty()) throw InvalidInput("assembly: package has no panel types");
  if (static_cast<long>(package.panels.size()) != faces)
    throw InvalidInput("assembly: package has " + std::to_string(package.panels.size()) +
                       " panels for " + std::to_string(faces) + " surface faces");
  internal::check_tolerance_positive(package, "assembly");
  internal::check_package_references(package, "assembly");
  for (const Panel& panel : package.panels)
    if (!(panel.quaternion_wxyz.norm() > 0.5))
      throw InvalidInput("assembly: panel " + panel.id + " has no rotation quaternion");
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


struct Accessor {
  int view = 0;
  int component_type = kFloat;
  std::size_t count = 0;
  const char* type = "VEC3";
  std::vector<double> min, max;  // POSITION only (glTF 2.0 §5.1.1)
};

struct View {
  std::size_t offset = 0, length = 0;
  int target = 0;  // 0: no vertex or index data (instancing attributes)
};

// The binary chunk: typed arrays, one buffer view per accessor, every view 4-byte aligned.
class BinaryChunk {
 public:
  int add_floats(const std::vector<float>& values, int components, int target, bool with_bounds) {
    Accessor accessor;
    accessor.view = add_view(values.data(), values.size() * sizeof(float), target);
    accessor.count = values.size() / components;
    accessor.type = components == 1 ? "SCALAR" : components == 2 ? "VEC2" : components == 3 ? "VEC3" : "VEC4";
    if (with_bounds) {
      accessor.min.assign(components, std::numeric_limits<double>::infinity());
      accessor.max.assign(components, -std::numeric_limits<double>::infinity());
      for (std::size_t i = 0; i < values.size(); ++i) {
        const std::size_t c = i % components;
        accessor.min[c] = std::min(accessor.min[c], static_cast<double>(values[i]));
        accessor.max[c] = std::max(accessor.max[c], static_cast<double>(values[i]));
      }
    }
    accessors.push_back(std::move(accessor));
    return static_cast<int>(accessors.size()) - 1;
  }

  int add_indices(const std::vector<std::uint32_t>& indices) {
    Accessor accessor;
    accessor.view = add_view(indices.data(), indices.size() * sizeof(std::uint32_t), kElementArrayBuffer);
    accessor.component_type = kUnsignedInt;
    accessor.count = indices.size();
    accessor.type = "SCALAR";
    accessors.push_back(std::move(accessor));
    return static_cast<int>(accessors.size()) - 1;
  }

  std::vector<unsigned char> bytes;
  std::vector<Accessor> accessors;
  std::vector<View> views;

 private:
  int add_view(const void* data, std::size_t length, int target) {
    bytes.resize((bytes.size() + 3) / 4 * 4, 0);
    views.push_back({bytes.size(), length, target});
    const auto* first = static_cast<const unsigned char*>(data);
    bytes.insert(bytes.end(), first, first + length);
    return static_cast<int>(views.size()) - 1;
  }
};

struct Material {
  std::string name;
  std::array<double, 4> base_colour{1, 1, 1, 1};
  bool has_base_colour = false;
  double roughness = 1.0;
  bool blend = false;
};

struct MeshRef {
  std::string name;
  int position = -1, normal = -1, colour = -1, indices = -1;
  int material = -1;
};

// Everything but the per-panel nodes, which are written straight from the package.
struct Assembly {
  BinaryChunk bin;
  std::vector<Material> materials;
  std::vector<MeshRef> meshes;
  std::vector<int> mesh_of_type;       // −1: the type has no panels
  std::vector<int> by_sequence;        // panels in installation order: the node order
  std::vector<std::array<int, 2>> instancing;  // per type: TRANSLATION, ROTATION accessors
  int audit_mesh = -1;
  double metres_per_unit = 1.0, mm_per_unit = 1000.0;
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();
};

std::array<double, 4> rotation_xyzw(const Panel& panel) {
  const Eigen::Vector4d q = panel.quaternion_wxyz.normalized();
  return {q[1], q[2], q[3], q[0]};
}

int add_type_mesh(Assembly& a, const PanelType& type, int material) {
  const Eigen::Matrix3d corners = canonical_corners(type.shape) * a.metres_per_unit;
  std::vector<float> positions, normals;
  for (int k = 0; k < 3; ++k) {
    for (int c = 0; c < 3; ++c) positions.push_back(static_cast<float>(corners(k, c)));
    normals.insert(normals.end(), {0.0f, 0.0f, 1.0f});  // the front face looks along +z
  }
  MeshRef mesh;
  mesh.name = type.id;
  mesh.position = a.bin.add_floats(positions, 3, kArrayBuffer, true);
  mesh.normal = a.bin.add_floats(normals, 3, kArrayBuffer, false);
  mesh.material = material;
  a.meshes.push_back(std::move(mesh));
  return static_cast<int>(a.meshes.size()) - 1;
}

int add_glass_material(Assembly& a, const PanelType& type, int type_index) {
  const internal::Rgb rgb = internal::srgb_to_linear(internal::type_colour(type_index));
  a.materials.push_back({type.id + " glass", {rgb[0], rgb[1], rgb[2], 0.6}, true, 0.1, true});
  return static_cast<int>(a.materials.size()) - 1;
}

void add_audit_mesh(Assembly& a, const Package& package) {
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
  positions.reserve(3 * surface.V.rows());
  normals.reserve(3 * surface.V.rows());
  colours.reserve(3 * surface.V.rows());
  for (int v = 0; v < surface.V.rows(); ++v) {
    const Eigen::Vector3d p = surface.V.row(v).transpose() * a.metres_per_unit - a.origin_m;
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
  indices.reserve(3 * surface.F.rows());
  for (int f = 0; f < surface.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) indices.push_back(static_cast<std::uint32_t>(surface.F(f, k)));

  a.materials.push_back({"Audit joint deviation", {1, 1, 1, 1}, false, 0.9, false});
  MeshRef mesh;
  mesh.name = "Audit surface";
  mesh.position = a.bin.add_floats(positions, 3, kArrayBuffer, true);
  mesh.normal = a.bin.add_floats(normals, 3, kArrayBuffer, false);
  mesh.colour = a.bin.add_floats(colours, 3, kArrayBuffer, false);
  mesh.indices = a.bin.add_indices(indices);
  mesh.material = static_cast<int>(a.materials.size()) - 1;
  a.meshes.push_back(std::move(mesh));
  a.audit_mesh = static_cast<int>(a.meshes.size()) - 1;
}

Assembly build_assembly(const Package& package, const AssemblyOptions& options) {
  Assembly a;
  a.metres_per_unit = tessella::metres_per_unit(package.job.units);
  a.mm_per_unit = 1000.0 * a.metres_per_unit;
  a.origin_m = internal::site_origin_m(package, options.far_from_origin_m);
  a.by_sequence.resize(package.panels.size());
  for (std::size_t i = 0; i < a.by_sequence.size(); ++i) a.by_sequence[i] = static_cast<int>(i);
  std::stable_sort(a.by_sequence.begin(), a.by_sequence.end(), [&](int x, int y) {
    return package.panels[x].sequence < package.panels[y].sequence;
  });
  std::vector<int> panel_count(package.types.size(), 0);
  for (const Panel& panel : package.panels) ++panel_count[panel.type];
  a.mesh_of_type.assign(package.types.size(), -1);
  for (std::size_t t = 0; t < package.types.size(); ++t) {
    if (panel_count[t] == 0) continue;
    const int material = add_glass_material(a, package.types[t], static_cast<int>(t));
    a.mesh_of_type[t] = add_type_mesh(a, package.types[t], material);
  }
  if (options.gpu_instancing) {
    a.instancing.assign(package.types.size(), {-1, -1});
    for (std::size_t t = 0; t < package.types.size(); ++t) {
      if (a.mesh_of_type[t] < 0) continue;
      std::vector<float> translations, rotations;
      for (int p : a.by_sequence) {
        const Panel& panel = package.panels[p];
        if (panel.type != static_cast<int>(t)) continue;
        const Eigen::Vector3d position = panel.translation * a.metres_per_unit - a.origin_m;
        for (int c = 0; c < 3; ++c) translations.push_back(static_cast<float>(position[c]));
        for (double q : rotation_xyzw(panel)) rotations.push_back(static_cast<float>(q));
      }
      a.instancing[t] = {a.bin.add_floats(translations, 3, 0, false), a.bin.add_floats(rotations, 4, 0, false)};
    }
  }
  add_audit_mesh(a, package);
  a.bin.bytes.resize((a.bin.bytes.size() + 3) / 4 * 4, 0);
  return a;
}

using internal::JsonWriter;

// The Facade and Audit nodes turn the source's Z up into glTF's Y up.
std::array<double, 4> z_up_to_y_up() { return {-std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5)}; }

template <class Sink>
void write_asset(JsonWriter<Sink>& j, const Package& package, const Assembly& a) {
  const double mm = a.mm_per_unit;
  j.key("asset").raw("{").key("extras").raw("{");
  j.key("corners_mm").string("panel corners in source (site) coordinates, Z up, millimetres").raw(",");
  j.key("input_sha256").string(package.job.input_sha256).raw(",");
  j.key("max_joint_dev").string("in source units; max_joint_dev_mm in millimetres").raw(",");
  j.key("project").string(package.job.project_name).raw(",");
  j.key("source_units").string(unit_name(package.job.units)).raw(",");
  j.key("source_up_axis").string("Z").raw(",");
  j.key("tolerance_mm").number(package.audit.tolerance_absolute * mm).raw(",");
  j.key("units").string("m").raw(",").key("up_axis").string("Y").raw("},");
  j.key("generator").string("tessella " + package.job.tool_version).raw(",").key("version").string("2.0").raw("}");
}

// A panel's node: its mesh is its type's, placed by rotation and translation; extras for tools.
template <class Sink>
void write_panel_node(JsonWriter<Sink>& j, const Package& package, const Assembly& a, const Panel& panel) {
  const PanelType& type = package.types[panel.type];
  const double mm = a.mm_per_unit;
  j.raw("{").key("extras").raw("{").key("corners_mm").raw("[");
  for (int k = 0; k < 3; ++k) {
    if (k > 0) j.raw(",");
    j.numbers(std::array<double, 3>{panel.corners(k, 0) * mm, panel.corners(k, 1) * mm, panel.corners(k, 2) * mm});
  }
  j.raw("],").key("face_mark").string(face_mark(panel)).raw(",");
  j.key("max_joint_dev").number(panel.max_joint_dev).raw(",");
  j.key("max_joint_dev_mm").number(panel.max_joint_dev * mm).raw(",");
  j.key("mesh_triangle").integer(panel.face).raw(",");
  j.key("panel_id").string(panel.id).raw(",");
  j.key("sequence").integer(panel.sequence).raw(",");
  j.key("type_id").string(type.id).raw(",");
  j.key("zone").integer(panel.zone).raw("},");
  j.key("mesh").integer(a.mesh_of_type[panel.type]).raw(",");
  j.key("name").string(panel.id).raw(",");
  j.key("rotation").numbers(rotation_xyzw(panel)).raw(",");
  const Eigen::Vector3d t = panel.translation * a.metres_per_unit - a.origin_m;
  j.key("translation").numbers(std::array<double, 3>{t.x(), t.y(), t.z()}).raw("}");
}

// With GPU instancing, one node per type whose panels are its instances, listed in extras.
template <class Sink>
void write_instanced_type_node(JsonWriter<Sink>& j, const Package& package, const Assembly& a, std::size_t t) {
  j.raw("{").key("extensions").raw("{").key("EXT_mesh_gpu_instancing").raw("{").key("attributes").raw("{");
  j.key("ROTATION").integer(a.instancing[t][1]).raw(",").key("TRANSLATION").integer(a.instancing[t][0]);
  j.raw("}}},").key("extras").raw("{");
  int count = 0;
  for (const Panel& panel : package.panels) count += panel.type == static_cast<int>(t) ? 1 : 0;
  j.key("count").integer(count).raw(",").key("panel_ids").raw("[");
  bool first = true;
  for (int p : a.by_sequence) {
    if (package.panels[p].type != static_cast<int>(t)) continue;
    if (!first) j.raw(",");
    first = false;
    j.string(package.panels[p].id);
  }
  j.raw("],").key("type_id").string(package.types[t].id).raw("},");
  j.key("mesh").integer(a.mesh_of_type[t]).raw(",").key("name").string(package.types[t].id).raw("}");
}

// Facade (the parent of the first `panel_nodes` nodes), Audit surface and Audit (its parent, hidden).
template <class Sink>
void write_group_nodes(JsonWriter<Sink>& j, const Package& package, const Assembly& a, int panel_nodes) {
  const int surface = panel_nodes + 1;
  j.raw("{").key("children").raw("[");
  for (int n = 0; n < panel_nodes; ++n) {
    if (n > 0) j.raw(",");
    j.integer(n);
  }
  j.raw("],").key("name").string("Facade").raw(",").key("rotation").numbers(z_up_to_y_up()).raw("},");
  j.raw("{").key("mesh").integer(a.audit_mesh).raw(",").key("name").string("Audit surface").raw("},");
  j.raw("{").key("children").raw("[").integer(surface).raw("],").key("extras").raw("{");
  j.key("colour_scale")
      .string("vertex colour = worst joint-end deviation at the vertex / tolerance: blue 0, green 0.5, red 1 and above")
      .raw(",");
  j.key("hidden").raw("true,").key("tolerance_mm").number(package.audit.tolerance_absolute * a.mm_per_unit).raw("},");
  j.key("name").string("Audit").raw(",").key("rotation").numbers(z_up_to_y_up()).raw("}");
}

struct SceneRoots {
  int facade = 0, audit = 0;  // node indices
};

// Nodes: the panels (or one per type), then Facade, Audit surface, Audit.
template <class Sink>
SceneRoots write_nodes(JsonWriter<Sink>& j, const Package& package, const Assembly& a,
                       const AssemblyOptions& options) {
  j.key("nodes").raw("[");
  int node_count = 0;
  if (!options.gpu_instancing) {
    for (int p : a.by_sequence) {
      if (node_count++ > 0) j.raw(",");
      write_panel_node(j, package, a, package.panels[p]);
    }
  } else {
    for (std::size_t t = 0; t < package.types.size(); ++t) {
      if (a.mesh_of_type[t] < 0) continue;
      if (node_count++ > 0) j.raw(",");
      write_instanced_type_node(j, package, a, t);
    }
  }
  if (node_count > 0) j.raw(",");
  write_group_nodes(j, package, a, node_count);
  j.raw("]");
  return {.facade = node_count, .audit = node_count + 2};
}

template <class Sink>
void write_scenes(JsonWriter<Sink>& j, const Assembly& a, const SceneRoots& roots) {
  j.key("scene").integer(0).raw(",").key("scenes").raw("[");
  for (int s = 0; s < 2; ++s) {
    if (s > 0) j.raw(",");
    j.raw("{").key("extras").raw("{");
    j.key("project_origin_applied").raw(a.origin_m.norm() > 0.0 ? "true" : "false").raw(",");
    j.key("project_origin_frame")
        .string("source axes (Z up), metres; site position = node translation + project_origin_m")
        .raw(",");
    j.key("project_origin_m").numbers(std::array<double, 3>{a.origin_m.x(), a.origin_m.y(), a.origin_m.z()});
    j.raw("},").key("name").string(s == 0 ? "Facade" : "Audit").raw(",");
    j.key("nodes").raw("[").integer(s == 0 ? roots.facade : roots.audit).raw("]}");
  }
  j.raw("]");
}

template <class Sink>
void write_meshes(JsonWriter<Sink>& j, const std::vector<MeshRef>& meshes) {
  j.key("meshes").array(meshes, [&](const MeshRef& mesh) {
    j.raw("{").key("name").string(mesh.name).raw(",").key("primitives").raw("[{").key("attributes").raw("{");
    if (mesh.colour >= 0) j.key("COLOR_0").integer(mesh.colour).raw(",");
    j.key("NORMAL").integer(mesh.normal).raw(",").key("POSITION").integer(mesh.position).raw("},");
    if (mesh.indices >= 0) j.key("indices").integer(mesh.indices).raw(",");
    j.key("material").integer(mesh.material).raw(",").key("mode").integer(4).raw("}]}");
  });
}

template <class Sink>
void write_materials(JsonWriter<Sink>& j, const std::vector<Material>& materials) {
  j.key("materials").array(materials, [&](const Material& material) {
    j.raw("{");
    if (material.blend) j.key("alphaMode").string("BLEND").raw(",");
    j.key("doubleSided").raw("true,").key("name").string(material.name).raw(",");
    j.key("pbrMetallicRoughness").raw("{");
    if (material.has_base_colour) j.key("baseColorFactor").numbers(material.base_colour).raw(",");
    j.key("metallicFactor").number(0.0).raw(",").key("roughnessFactor").number(material.roughness).raw("}}");
  });
}

// The binary chunk's accessors, buffer views and its one buffer.
template <class Sink>
void write_buffers(JsonWriter<Sink>& j, const BinaryChunk& bin) {
  j.key("accessors").array(bin.accessors, [&](const Accessor& accessor) {
    j.raw("{").key("bufferView").integer(accessor.view).raw(",");
    j.key("componentType").integer(accessor.component_type).raw(",");
    j.key("count").integer(static_cast<long long>(accessor.count)).raw(",");
    if (!accessor.max.empty()) {
      j.key("max").numbers(accessor.max).raw(",");
      j.key("min").numbers(accessor.min).raw(",");
    }
    j.key("type").string(accessor.type).raw("}");
  });
  j.raw(",").key("bufferViews").array(bin.views, [&](const View& view) {
    j.raw("{").key("buffer").integer(0).raw(",").key("byteLength").integer(static_cast<long long>(view.length));
    if (view.offset > 0) j.raw(",").key("byteOffset").integer(static_cast<long long>(view.offset));
    if (view.target != 0) j.raw(",").key("target").integer(view.target);
    j.raw("}");
  });
  j.raw(",").key("buffers").raw("[{").key("byteLength").integer(static_cast<long long>(bin.bytes.size()));
  j.raw("}]");
}

// The JSON chunk (glTF 2.0 §5): the asset, nodes, scenes, meshes, materials and the binary chunk's layout.
template <class Sink>
void write_json(Sink& sink, const Package& package, const Assembly& a, const AssemblyOptions& options) {
  JsonWriter<Sink> j(sink);
  j.raw("{");
  write_asset(j, package, a);
  j.raw(",");
  if (options.gpu_instancing) j.key("extensionsUsed").raw("[").string("EXT_mesh_gpu_instancing").raw("],");
  const SceneRoots roots = write_nodes(j, package, a, options);
  j.raw(",");
  write_scenes(j, a, roots);
  j.raw(",");
  write_meshes(j, a.meshes);
  j.raw(",");
  write_materials(j, a.materials);
  j.raw(",");
  write_buffers(j, a.bin);
  j.raw("}");
}

void put_u32(std::ostream& out, std::uint64_t value) {
  const unsigned char bytes[4] = {static_cast<unsigned char>(value), static_cast<unsigned char>(value >> 8),
                                  static_cast<unsigned char>(value >> 16), static_cast<unsigned char>(value >> 24)};
  out.write(reinterpret_cast<const char*>(bytes), 4);
}

}  // namespace

void write_assembly_glb(const std::string& path, const Package& package,
                        const AssemblyOptions& options) {
  check_package(package);
  const Assembly assembly = build_assembly(package, options);
  internal::ByteCounter counter;
  write_json(counter, package, assembly, options);
  const std::uint64_t json_padded = (counter.bytes + 3) / 4 * 4;
  const std::uint64_t total = 12 + 8 + json_padded + 8 + assembly.bin.bytes.size();
  if (total > std::numeric_limits<std::uint32_t>::max())
    throw IoError(path + ": the assembly exceeds the 4 GiB a GLB file can hold");
  write_file_atomically(
      path,
      [&](std::ostream& out) {
        out.write("glTF", 4);
        put_u32(out, 2);
        put_u32(out, total);
        put_u32(out, json_padded);
        out.write("JSON", 4);
        internal::BufferedStream stream{out, {}};
        write_json(stream, package, assembly, options);
        stream.flush();
        out.write("   ", static_cast<std::streamsize>(json_padded - counter.bytes));  // spaces pad JSON
        put_u32(out, assembly.bin.bytes.size());
        out.write("BIN\0", 4);
        out.write(reinterpret_cast<const char*>(assembly.bin.bytes.data()),
                  static_cast<std::streamsize>(assembly.bin.bytes.size()));
      },
      true);
}

}  // namespace tessella
