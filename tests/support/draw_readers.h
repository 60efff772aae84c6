#pragma once
#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace tessella::testing {

/// A DXF read back by ezdxf (tests/support/draw_check.py dxf): version, header units, recover and
/// audit fixes/errors, layers and modelspace entities. Fails the calling test (ADD_FAILURE) and
/// returns null when the script fails.
nlohmann::json read_dxf_back(const std::filesystem::path& dxf);

/// An SVG read back by Python's xml.etree (draw_check.py svg): size in mm, viewBox, group ids,
/// CUT polygons and LABEL texts in user units.
nlohmann::json read_svg_back(const std::filesystem::path& svg);

/// The SVG 1.1 DTD of w3c-sgml-lib.
std::filesystem::path svg11_dtd();

/// Runs `xmllint --noout --nonet --dtdvalid svg11_dtd()`; returns "" when valid, else its output.
std::string svg_dtd_errors(const std::filesystem::path& svg);

/// Renders with `rsvg-convert` at 25.4 dpi (1 px per mm) and returns the PNG's width and height in
/// pixels, read from its IHDR chunk; {-1, -1} when rendering fails.
std::array<int, 2> rendered_size_px_at_25_4_dpi(const std::filesystem::path& svg);

/// Points of an entity of read_dxf_back().
std::vector<Eigen::Vector2d> entity_points(const nlohmann::json& entity);

/// Problems that no drawing may have, one line each: entities on layer 0, zero-length lines or
/// repeated consecutive vertices, duplicate entities (same type, layer, point set and text).
std::vector<std::string> dxf_hygiene_problems(const nlohmann::json& dxf);

/// Distance between two triangles, 0 when their interiors overlap (separating axes, then
/// vertex–edge distances).
double draw_triangle_distance(const std::array<Eigen::Vector2d, 3>& a,
                              const std::array<Eigen::Vector2d, 3>& b);

}  // namespace tessella::testing
