#include "io/csv_table.h"
#include "io/mesh_file_text.h"
#include "package/read_package.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "fabricate/repeat_share.h"
#include "package/audit_json.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

using internal::CsvTable;

CsvTable read_table(const fs::path& path) { return internal::read_csv_table(path); }

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ';'))
    if (!item.empty()) items.push_back(item);
  return items;
}

void read_types_table(const fs::path& path, Package& package) {
  const Panelization& p = package.panelization;
  const long face_count = p.surface.F.rows();
  const CsvTable types = read_table(path);
  package.types.resize(p.types.size());
  for (size_t t = 0; t < types.rows.size(); ++t) {
    PanelType& type = package.types[t];
    type.id = types.text(t, "type_id");
    type.shape = p.types[t];
    type.count = static_cast<int>(types.integer(t, "count", 0, face_count));
    type.front_count = static_cast<int>(types.integer(t, "front_count", 0, face_count));
    type.back_count = static_cast<int>(types.integer(t, "back_count", 0, face_count));
    type.area = types.real(t, "area");
    for (int k = 0; k < 3; ++k) {
      type.edge_lengths[k] = types.real(t, "l" + std::to_string(k));
      type.angles_deg[k] = types.real(t, "a" + std::to_string(k));
    }
    type.template_deviation = types.real(t, "template_dev");
  }
}

// One row of panels.csv's package columns (read_run_folder checked faces, types and corners).
void read_panel_row(const CsvTable& panels, size_t r, int f, const Panelization& p, Panel& panel) {
  const long face_count = p.surface.F.rows(), vertex_count = p.surface.V.rows();
  panel.id = panels.text(r, "panel_id");
  panel.face = f;
  panel.type = p.type_of_face[f];
  panel.is_back = p.is_back[f] != 0;
  panel.corners = panel_corner_rows(p, f);
  panel.zone = static_cast<int>(panels.integer(r, "zone", 0, face_count));
  panel.sequence = static_cast<int>(panels.integer(r, "sequence", 1, face_count));
  for (int i = 0; i < 3; ++i) {
    panel.centroid[i] = panels.real(r, std::string("c") + "xyz"[i]);
    panel.normal[i] = panels.real(r, std::string("n") + "xyz"[i]);
    panel.translation[i] = panels.real(r, std::string("t") + "xyz"[i]);
  }
  for (int i = 0; i < 4; ++i) panel.quaternion_wxyz[i] = panels.real(r, std::string("q") + "wxyz"[i]);
  if (std::abs(panel.quaternion_wxyz.norm() - 1.0) > 1e-9) panels.fail_at(r, "quaternion is not of unit length");
  const Eigen::Vector4d& q = panel.quaternion_wxyz;
  panel.rotation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  panel.area = panels.real(r, "area");
  panel.max_joint_dev = panels.real(r, "max_joint_dev");
  for (int k = 0; k < 3; ++k) {
    panel.nodes[k] = static_cast<int>(panels.integer(r, "node" + std::to_string(k), 0, vertex_count - 1));
    if (panel.nodes[k] != p.surface.F(f, k))
      panels.fail_at(r, "node" + std::to_string(k) + " is not vertex " + std::to_string(k) + " of face " +
                            std::to_string(f) + " in surface.obj");
    panel.drawing_corner[k] = static_cast<int>(panels.integer(r, "dc" + std::to_string(k), 0, 2));
  }
}

// Panel IDs to indices, for the tables that refer to panels.
struct PanelIndex {
  std::map<std::string, int> of_id;
  int operator()(const CsvTable& table, size_t row, const std::string& id) const {
    const auto it = of_id.find(id);
    if (it == of_id.end()) table.fail_at(row, "unknown panel ID '" + id + "'");
    return it->second;
  }
};

// panels.csv's package columns, the neighbours, and each type's panels in sequence order.
PanelIndex read_panels_table(const fs::path& path, Package& package) {
  const long face_count = package.panelization.surface.F.rows();
  const CsvTable panels = read_table(path);
  // `mesh_triangle`; `face` in packages written before it.
  const std::string triangle = panels.find_column("mesh_triangle") >= 0 ? "mesh_triangle" : "face";
  package.panels.resize(face_count);
  PanelIndex index;
  std::vector<size_t> row_of_face(face_count);
  for (size_t r = 0; r < panels.rows.size(); ++r) {
    const int f = static_cast<int>(panels.integer(r, triangle, 0, face_count - 1));
    row_of_face[f] = r;
    read_panel_row(panels, r, f, package.panelization, package.panels[f]);
    if (!index.of_id.emplace(package.panels[f].id, f).second)
      panels.fail_at(r, "duplicate panel_id " + package.panels[f].id);
  }
  std::vector<char> sequence_seen(face_count + 1, 0);
  for (int f = 0; f < face_count; ++f) {
    const int s = package.panels[f].sequence;
    if (sequence_seen[s]) panels.fail_at(row_of_face[f], "sequence " + std::to_string(s) + " appears twice");
    sequence_seen[s] = 1;
  }
  for (int f = 0; f < face_count; ++f)
    for (const std::string& id : split_list(panels.text(row_of_face[f], "neighbours")))
      package.panels[f].neighbours.push_back(index(panels, row_of_face[f], id));
  std::vector<std::pair<int, int>> by_sequence;
  for (int f = 0; f < face_count; ++f) by_sequence.emplace_back(package.panels[f].sequence, f);
  std::sort(by_sequence.begin(), by_sequence.end());
  for (const auto& [sequence, f] : by_sequence) package.types[package.panels[f].type].panels.push_back(f);
  return index;
}

std::vector<Joint> read_joints_table(const fs::path& path, const PanelIndex& panel_index, long vertex_count) {
  const CsvTable joints = read_table(path);
  std::vector<Joint> read;
  for (size_t r = 0; r < joints.rows.size(); ++r) {
    Joint j;
    j.id = joints.text(r, "joint_id");
    j.panel_a = panel_index(joints, r, joints.text(r, "panel_a"));
    j.panel_b = panel_index(joints, r, joints.text(r, "panel_b"));
    j.node_u = static_cast<int>(joints.integer(r, "node_u", 0, vertex_count - 1));
    j.node_v = static_cast<int>(joints.integer(r, "node_v", 0, vertex_count - 1));
    j.length = joints.real(r, "length");
    j.dev_u = joints.real(r, "dev_u");
    j.dev_v = joints.real(r, "dev_v");
    j.dev = joints.real(r, "dev");
    j.gap = joints.real(r, "gap");
    j.slip = joints.real(r, "slip");
    j.step = joints.real(r, "step");
    const std::string& status = joints.text(r, "status");
    if (status != "pass" && status != "fail") joints.fail_at(r, "status is '" + status + "', expected pass or fail");
    j.pass = status == "pass";
    read.push_back(std::move(j));
  }
  return read;
}

std::vector<Member> read_members_table(const fs::path& path, long vertex_count, std::map<std::string, int>& member_of_id) {
  const CsvTable members = read_table(path);
  std::vector<Member> read;
  for (size_t r = 0; r < members.rows.size(); ++r) {
    Member m;
    m.id = members.text(r, "member_id");
    if (!member_of_id.emplace(m.id, static_cast<int>(r)).second) members.fail_at(r, "duplicate member_id " + m.id);
    m.node_u = static_cast<int>(members.integer(r, "node_u", 0, vertex_count - 1));
    m.node_v = static_cast<int>(members.integer(r, "node_v", 0, vertex_count - 1));
    m.length = members.real(r, "length");
    m.dihedral_deg = members.real(r, "dihedral_deg");
    m.is_boundary = members.flag(r, "boundary");
    m.member_type = members.text(r, "member_type");
    read.push_back(std::move(m));
  }
  return read;
}

std::vector<Node> read_nodes_table(const fs::path& path, const PanelIndex& panel_index, long vertex_count,
                                   const std::map<std::string, int>& member_of_id) {
  const CsvTable nodes = read_table(path);
  if (static_cast<long>(nodes.rows.size()) != vertex_count)
    nodes.fail(std::to_string(nodes.rows.size()) + " nodes, but surface.obj has " + std::to_string(vertex_count) +
               " vertices");
  std::vector<Node> read;
  for (size_t r = 0; r < nodes.rows.size(); ++r) {
    Node n;
    n.index = static_cast<int>(nodes.integer(r, "node", 0, vertex_count - 1));
    n.position = Eigen::Vector3d(nodes.real(r, "x"), nodes.real(r, "y"), nodes.real(r, "z"));
    n.valence = static_cast<int>(nodes.integer(r, "valence", 0, vertex_count));
    n.is_boundary = nodes.flag(r, "boundary");
    for (const std::string& id : split_list(nodes.text(r, "panels"))) n.panels.push_back(panel_index(nodes, r, id));
    for (const std::string& id : split_list(nodes.text(r, "members"))) {
      const auto it = member_of_id.find(id);
      if (it == member_of_id.end()) nodes.fail_at(r, "unknown member ID '" + id + "'");
      n.members.push_back(it->second);
    }
    read.push_back(std::move(n));
  }
  return read;
}

}  // namespace

Package read_package(const std::string& folder) {
  RunFolder run = read_run_folder(folder);
  Package package;
  package.run = std::move(run.info);
  package.panelization = std::move(run.panelization);
  package.job.input_path = package.run.input_path;
  package.job.input_sha256 = package.run.input_sha256;
  package.job.units = package.run.units;
  const long vertex_count = package.panelization.surface.V.rows();
  const fs::path dir(folder);
  read_types_table(dir / "types.csv", package);
  const PanelIndex panel_index = read_panels_table(dir / "panels.csv", package);
  package.joints = read_joints_table(dir / "joints.csv", panel_index, vertex_count);
  std::map<std::string, int> member_of_id;
  package.members = read_members_table(dir / "members.csv", vertex_count, member_of_id);
  package.nodes = read_nodes_table(dir / "nodes.csv", panel_index, vertex_count, member_of_id);
  package.audit = read_audit_json((dir / "audit.json").string(),
                                  repeat_share(package.panelization.type_of_face,
                                               static_cast<int>(package.panelization.types.size())));
  return package;
}

}  // namespace tessella
