#include "formats/write_package_tables.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "formats/atomic_output.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

std::string number(double value) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

void write_panels(const fs::path& path, const Package& package) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "panel_id,type_id,face,x0,y0,z0,x1,y1,z1,x2,y2,z2,hand,zone,sequence,cx,cy,cz,nx,ny,nz,"
           "qw,qx,qy,qz,tx,ty,tz,area,max_joint_dev,node0,node1,node2,dc0,dc1,dc2,neighbours\n";
    for (const Panel& panel : package.panels) {
      out << panel.id << ',' << package.types[panel.type].id << ',' << panel.face;
      for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i) out << ',' << number(panel.corners(k, i));
      out << ',' << (panel.is_back ? "back" : "front") << ',' << panel.zone << ',' << panel.sequence;
      for (int i = 0; i < 3; ++i) out << ',' << number(panel.centroid[i]);
      for (int i = 0; i < 3; ++i) out << ',' << number(panel.normal[i]);
      for (int i = 0; i < 4; ++i) out << ',' << number(panel.quaternion_wxyz[i]);
      for (int i = 0; i < 3; ++i) out << ',' << number(panel.translation[i]);
      out << ',' << number(panel.area) << ',' << number(panel.max_joint_dev);
      for (int k = 0; k < 3; ++k) out << ',' << panel.nodes[k];
      for (int k = 0; k < 3; ++k) out << ',' << panel.drawing_corner[k];
      out << ',';
      for (size_t i = 0; i < panel.neighbours.size(); ++i)
        out << (i ? ";" : "") << package.panels[panel.neighbours[i]].id;
      out << '\n';
    }
  });
}

void write_types(const fs::path& path, const Package& package) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "type_id,count,front_count,back_count,x1,x2,y2,l0,l1,l2,a0,a1,a2,area,template_dev\n";
    for (const PanelType& type : package.types) {
      out << type.id << ',' << type.count << ',' << type.front_count << ',' << type.back_count << ','
          << number(type.shape.x1) << ',' << number(type.shape.x2) << ',' << number(type.shape.y2);
      for (double l : type.edge_lengths) out << ',' << number(l);
      for (double a : type.angles_deg) out << ',' << number(a);
      out << ',' << number(type.area) << ',' << number(type.template_deviation) << '\n';
    }
  });
}

void write_joints(const fs::path& path, const Package& package) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "joint_id,panel_a,panel_b,node_u,node_v,length,dev_u,dev_v,dev,gap,slip,step,status\n";
    for (const Joint& j : package.joints)
      out << j.id << ',' << package.panels[j.panel_a].id << ',' << package.panels[j.panel_b].id << ',' << j.node_u
          << ',' << j.node_v << ',' << number(j.length) << ',' << number(j.dev_u) << ',' << number(j.dev_v) << ','
          << number(j.dev) << ',' << number(j.gap) << ',' << number(j.slip) << ',' << number(j.step) << ','
          << (j.pass ? "pass" : "fail") << '\n';
  });
}

void write_nodes(const fs::path& path, const Package& package) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "node,x,y,z,valence,boundary,panels,members\n";
    for (const Node& node : package.nodes) {
      out << node.index << ',' << number(node.position.x()) << ',' << number(node.position.y()) << ','
          << number(node.position.z()) << ',' << node.valence << ',' << (node.is_boundary ? 1 : 0) << ',';
      for (size_t i = 0; i < node.panels.size(); ++i) out << (i ? ";" : "") << package.panels[node.panels[i]].id;
      out << ',';
      for (size_t i = 0; i < node.members.size(); ++i) out << (i ? ";" : "") << package.members[node.members[i]].id;
      out << '\n';
    }
  });
}

void write_members(const fs::path& path, const Package& package) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "member_id,node_u,node_v,length,dihedral_deg,boundary,member_type\n";
    for (const Member& m : package.members)
      out << m.id << ',' << m.node_u << ',' << m.node_v << ',' << number(m.length) << ',' << number(m.dihedral_deg)
          << ',' << (m.is_boundary ? 1 : 0) << ',' << m.member_type << '\n';
  });
}

void write_audit(const fs::path& path, const Package& package) {
  write_file_atomically(path, audit_summary_json(package.audit, package.job.units, 2) + "\n");
}

}  // namespace

void write_package_tables(const std::string& folder, const Package& package) {
  const fs::path dir(folder);
  write_panels(dir / "panels.csv", package);
  write_types(dir / "types.csv", package);
  write_joints(dir / "joints.csv", package);
  write_nodes(dir / "nodes.csv", package);
  write_members(dir / "members.csv", package);
  write_audit(dir / "audit.json", package);
}


std::string audit_summary_json(const AuditSummary& a, LengthUnit units, int indent) {
  nlohmann::ordered_json json;
  json["tolerance"] = {{"absolute", a.tolerance_absolute}, {"relative", a.tolerance_relative}, {"units", unit_name(units)}};
  json["counts"] = {{"panels", a.panels}, {"types", a.types}, {"joints", a.joints}};
  json["joint_dev"] = {{"max", a.dev_max}, {"mean", a.dev_mean}, {"rms", a.dev_rms}, {"p95", a.dev_p95}};
  json["gap"] = {{"max_opening", a.max_opening}, {"max_overlap", a.max_overlap}};
  json["slip"] = {{"max", a.max_slip}};
  json["step"] = {{"max", a.max_step}};
  json["corner_dev"] = {{"max", a.corner_dev_max}, {"mean", a.corner_dev_mean}, {"rms", a.corner_dev_rms}};
  json["surface_dev"] = {{"max", a.surface_dev_max}, {"mean", a.surface_dev_mean}};
  json["violations"] = a.violations;
  json["pass"] = a.pass;
  json["worst"] = nlohmann::ordered_json::array();
  for (const JointRef& w : a.worst)
    json["worst"].push_back({{"joint_id", w.joint_id}, {"panel_a", w.panel_a}, {"panel_b", w.panel_b}, {"dev", w.dev}});
  return json.dump(indent);
}

}  // namespace tessella
