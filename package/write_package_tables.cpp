#include "package/write_package_tables.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

#include <nlohmann/json.hpp>

#include "io/atomic_output.h"
#include "package/audit_json.h"
#include "io/csv_table.h"

namespace tessella {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

// CSV text into a buffer handed to the stream a megabyte at a time; numbers by std::to_chars
// (shortest text that reads back to the same double), not through iostreams or printf.
class CsvOut {
 public:
  explicit CsvOut(std::ostream& out) : out_(out) { text_.reserve(kFlush + 4096); }
  CsvOut& operator<<(std::string_view s) {
    text_.append(s);
    return *this;
  }
  CsvOut& operator<<(char c) {
    text_ += c;
    return *this;
  }
  CsvOut& operator<<(int v) {
    char digits[16];
    text_.append(digits, std::to_chars(digits, digits + sizeof digits, v).ptr);
    return *this;
  }
  CsvOut& field(double v) {  // ",v"
    text_ += ',';
    return number(v);
  }
  CsvOut& number(double v) {
    char digits[32];
    text_.append(digits, std::to_chars(digits, digits + sizeof digits, v).ptr);
    return *this;
  }
  void end_line() {
    text_ += '\n';
    if (text_.size() >= kFlush) flush();
  }
  void flush() {
    out_.write(text_.data(), static_cast<std::streamsize>(text_.size()));
    text_.clear();
  }

 private:
  static constexpr std::size_t kFlush = 1 << 20;
  std::ostream& out_;
  std::string text_;
};

void write_csv(const fs::path& path, const std::function<void(CsvOut&)>& rows) {
  write_file_atomically(
      path,
      [&](std::ostream& stream) {
        CsvOut out(stream);
        rows(out);
        out.flush();
      },
      true);
}

void write_panels(const fs::path& path, const Package& package) {
  write_csv(path, [&](CsvOut& out) {
    out << internal::units_header({{"panel_id"}, {"type_id"}, {"mesh_triangle"}, {"x0", internal::ColumnUnit::length}, {"y0", internal::ColumnUnit::length}, {"z0", internal::ColumnUnit::length}, {"x1", internal::ColumnUnit::length}, {"y1", internal::ColumnUnit::length}, {"z1", internal::ColumnUnit::length}, {"x2", internal::ColumnUnit::length}, {"y2", internal::ColumnUnit::length}, {"z2", internal::ColumnUnit::length}, {"face_mark"}, {"zone"}, {"sequence"}, {"cx", internal::ColumnUnit::length}, {"cy", internal::ColumnUnit::length}, {"cz", internal::ColumnUnit::length}, {"nx"}, {"ny"}, {"nz"}, {"qw"}, {"qx"}, {"qy"}, {"qz"}, {"tx", internal::ColumnUnit::length}, {"ty", internal::ColumnUnit::length}, {"tz", internal::ColumnUnit::length}, {"area", internal::ColumnUnit::area}, {"max_joint_dev", internal::ColumnUnit::length}, {"node0"}, {"node1"}, {"node2"}, {"dc0"}, {"dc1"}, {"dc2"}, {"neighbours"}}, package.job.units) << "\n";
    for (const Panel& panel : package.panels) {
      out << panel.id << ',' << package.types[panel.type].id << ',' << panel.face;
      for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i) out.field(panel.corners(k, i));
      out << ',' << face_mark(panel) << ',' << panel.zone << ',' << panel.sequence;
      for (int i = 0; i < 3; ++i) out.field(panel.centroid[i]);
      for (int i = 0; i < 3; ++i) out.field(panel.normal[i]);
      for (int i = 0; i < 4; ++i) out.field(panel.quaternion_wxyz[i]);
      for (int i = 0; i < 3; ++i) out.field(panel.translation[i]);
      out.field(panel.area).field(panel.max_joint_dev);
      for (int k = 0; k < 3; ++k) out << ',' << panel.nodes[k];
      for (int k = 0; k < 3; ++k) out << ',' << panel.drawing_corner[k];
      out << ',';
      for (size_t i = 0; i < panel.neighbours.size(); ++i)
        out << (i ? ";" : "") << package.panels[panel.neighbours[i]].id;
      out.end_line();
    }
  });
}

void write_types(const fs::path& path, const Package& package) {
  write_csv(path, [&](CsvOut& out) {
    out << internal::units_header({{"type_id"}, {"count"}, {"front_count"}, {"back_count"}, {"x1", internal::ColumnUnit::length}, {"x2", internal::ColumnUnit::length}, {"y2", internal::ColumnUnit::length}, {"l0", internal::ColumnUnit::length}, {"l1", internal::ColumnUnit::length}, {"l2", internal::ColumnUnit::length}, {"a0", internal::ColumnUnit::angle}, {"a1", internal::ColumnUnit::angle}, {"a2", internal::ColumnUnit::angle}, {"area", internal::ColumnUnit::area}, {"template_dev", internal::ColumnUnit::length}}, package.job.units) << "\n";
    for (const PanelType& type : package.types) {
      out << type.id << ',' << type.count << ',' << type.front_count << ',' << type.back_count;
      for (double v : {type.shape.x1, type.shape.x2, type.shape.y2}) out.field(v);
      for (double l : type.edge_lengths) out.field(l);
      for (double a : type.angles_deg) out.field(a);
      out.field(type.area);
      out.field(type.template_deviation);
      out.end_line();
    }
  });
}

void write_joints(const fs::path& path, const Package& package) {
  write_csv(path, [&](CsvOut& out) {
    out << internal::units_header({{"joint_id"}, {"panel_a"}, {"panel_b"}, {"node_u"}, {"node_v"}, {"length", internal::ColumnUnit::length}, {"dev_u", internal::ColumnUnit::length}, {"dev_v", internal::ColumnUnit::length}, {"dev", internal::ColumnUnit::length}, {"gap", internal::ColumnUnit::length}, {"slip", internal::ColumnUnit::length}, {"step", internal::ColumnUnit::length}, {"status"}}, package.job.units) << "\n";
    for (const Joint& j : package.joints) {
      out << j.id << ',' << package.panels[j.panel_a].id << ',' << package.panels[j.panel_b].id << ',' << j.node_u
          << ',' << j.node_v;
      for (double v : {j.length, j.dev_u, j.dev_v, j.dev, j.gap, j.slip, j.step}) out.field(v);
      out << ',' << (j.pass ? "pass" : "fail");
      out.end_line();
    }
  });
}

void write_nodes(const fs::path& path, const Package& package) {
  write_csv(path, [&](CsvOut& out) {
    out << internal::units_header({{"node"}, {"x", internal::ColumnUnit::length}, {"y", internal::ColumnUnit::length}, {"z", internal::ColumnUnit::length}, {"valence"}, {"boundary"}, {"panels"}, {"members"}}, package.job.units) << "\n";
    for (const Node& node : package.nodes) {
      out << node.index;
      for (int i = 0; i < 3; ++i) out.field(node.position[i]);
      out << ',' << node.valence << ',' << (node.is_boundary ? '1' : '0') << ',';
      for (size_t i = 0; i < node.panels.size(); ++i) out << (i ? ";" : "") << package.panels[node.panels[i]].id;
      out << ',';
      for (size_t i = 0; i < node.members.size(); ++i) out << (i ? ";" : "") << package.members[node.members[i]].id;
      out.end_line();
    }
  });
}

void write_members(const fs::path& path, const Package& package) {
  write_csv(path, [&](CsvOut& out) {
    out << internal::units_header({{"member_id"}, {"node_u"}, {"node_v"}, {"length", internal::ColumnUnit::length}, {"dihedral_deg"}, {"boundary"}, {"member_type"}}, package.job.units) << "\n";
    for (const Member& m : package.members) {
      out << m.id << ',' << m.node_u << ',' << m.node_v;
      out.field(m.length).field(m.dihedral_deg) << ',' << (m.is_boundary ? '1' : '0') << ',' << m.member_type;
      out.end_line();
    }
  });
}

// A remeshed run's audit.json says so first ("layout": the note); the others keep their bytes.
void write_audit(const fs::path& path, const Package& package) {
  const std::optional<std::string> note = package.run.layout ? std::optional(package.run.layout->note) : std::nullopt;
  write_file_atomically(path, audit_json_text(package.audit, package.job.units, note, 2));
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

}  // namespace tessella
