#include "tests/support/draw_readers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <tuple>

#include "tests/support/paths.h"

namespace tessella::testing {

namespace {

nlohmann::json run_script(const std::string& mode, const std::filesystem::path& file) {
  const auto script = source_dir() / "tests" / "support" / "draw_check.py";
  const CommandResult r = run_command(std::string(debian_python()) + " " + testing::quoted(script) + " " +
                                      mode + " " + testing::quoted(file));
  if (r.exit_code != 0) {
    ADD_FAILURE() << "draw_check.py " << mode << " " << file << " failed (" << r.exit_code
                  << "): " << r.err;
    return nullptr;
  }
  return nlohmann::json::parse(r.out);
}

}  // namespace

nlohmann::json read_dxf_back(const std::filesystem::path& dxf) { return run_script("dxf", dxf); }
nlohmann::json read_svg_back(const std::filesystem::path& svg) { return run_script("svg", svg); }

std::filesystem::path svg11_dtd() {
  return "/usr/share/xml/w3c-sgml-lib/schema/dtd/REC-SVG11-20110816/svg11.dtd";
}

std::string svg_dtd_errors(const std::filesystem::path& svg) {
  if (!std::filesystem::exists(svg11_dtd()))
    return "missing " + svg11_dtd().string() + " (w3c-sgml-lib)";
  const CommandResult r =
      run_command("xmllint --noout --nonet --dtdvalid " + testing::quoted(svg11_dtd()) + " " + testing::quoted(svg));
  return r.exit_code == 0 ? "" : "exit " + std::to_string(r.exit_code) + ": " + r.err + r.out;
}

std::array<int, 2> rendered_size_px_at_25_4_dpi(const std::filesystem::path& svg) {
  const auto png = svg.parent_path() / (svg.stem().string() + ".render.png");
  const CommandResult r = run_command("rsvg-convert --dpi-x 25.4 --dpi-y 25.4 -f png -o " +
                                      testing::quoted(png) + " " + testing::quoted(svg));
  if (r.exit_code != 0) return {-1, -1};
  std::ifstream in(png, std::ios::binary);
  unsigned char header[24] = {};
  in.read(reinterpret_cast<char*>(header), sizeof header);
  std::filesystem::remove(png);
  if (!in || header[1] != 'P' || header[2] != 'N' || header[3] != 'G') return {-1, -1};
  const auto be32 = [&](int at) {
    return (header[at] << 24) | (header[at + 1] << 16) | (header[at + 2] << 8) | header[at + 3];
  };
  return {be32(16), be32(20)};
}

std::vector<Eigen::Vector2d> entity_points(const nlohmann::json& entity) {
  std::vector<Eigen::Vector2d> points;
  if (!entity.contains("points")) return points;
  for (const auto& p : entity["points"])
    points.emplace_back(p[0].get<double>(), p[1].get<double>());
  return points;
}

std::vector<std::string> dxf_hygiene_problems(const nlohmann::json& dxf) {
  // 1e-6 mm: coordinates are printed with 16 digits, so equal points read back equal.
  constexpr double same_mm = 1e-6;
  std::vector<std::string> problems;
  std::set<std::tuple<std::string, std::string, std::vector<std::pair<long long, long long>>,
                      std::string>>
      seen;
  int index = 0;
  for (const auto& e : dxf["entities"]) {
    const std::string type = e["type"], layer = e["layer"];
    const std::string where = type + " #" + std::to_string(index++) + " on " + layer;
    if (layer == "0") problems.push_back(where + ": on layer 0");
    const auto points = entity_points(e);
    if (type != "TEXT") {
      for (size_t i = 1; i < points.size(); ++i)
        if ((points[i] - points[i - 1]).norm() <= same_mm)
          problems.push_back(where + ": zero-length segment");
      if (points.size() < 2) problems.push_back(where + ": fewer than 2 points");
    }
    std::vector<std::pair<long long, long long>> key;
    for (const auto& p : points)
      key.emplace_back(std::llround(p.x() / same_mm), std::llround(p.y() / same_mm));
    std::sort(key.begin(), key.end());
    const std::string text = e.contains("text") ? e["text"].get<std::string>() : "";
    if (!seen.insert({type, layer, key, text}).second)
      problems.push_back(where + ": duplicate entity");
  }
  return problems;
}

double draw_triangle_distance(const std::array<Eigen::Vector2d, 3>& a,
                              const std::array<Eigen::Vector2d, 3>& b) {
  bool separated = false;
  for (const auto* t : {&a, &b})
    for (int k = 0; k < 3 && !separated; ++k) {
      const Eigen::Vector2d e = (*t)[(k + 1) % 3] - (*t)[k];
      const Eigen::Vector2d n(-e.y(), e.x());
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (const auto& p : a) amin = std::min(amin, n.dot(p)), amax = std::max(amax, n.dot(p));
      for (const auto& p : b) bmin = std::min(bmin, n.dot(p)), bmax = std::max(bmax, n.dot(p));
      separated = amax <= bmin + 1e-9 * n.norm() || bmax <= amin + 1e-9 * n.norm();
    }
  if (!separated) return 0.0;
  const auto point_segment = [](const Eigen::Vector2d& p, const Eigen::Vector2d& s,
                                const Eigen::Vector2d& t) {
    const Eigen::Vector2d e = t - s;
    const double u = std::clamp((p - s).dot(e) / e.squaredNorm(), 0.0, 1.0);
    return (s + u * e - p).norm();
  };
  double d = 1e300;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      d = std::min(d, point_segment(a[i], b[k], b[(k + 1) % 3]));
      d = std::min(d, point_segment(b[i], a[k], a[(k + 1) % 3]));
    }
  return d;
}

}  // namespace tessella::testing
