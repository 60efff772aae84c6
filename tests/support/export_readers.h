#pragma once
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace tessella::testing {

/// The Khronos glTF-Validator's report and the file's content, from tests/support/gltf_validate.js
/// (see there): {report, gltf, world_positions, instance_world_positions, accessors}. Fails the
/// calling test (ADD_FAILURE) and returns null when node or the script fails.
nlohmann::json validate_gltf(const std::filesystem::path& glb, const std::string& accessors = "");

/// The IFC file as web-ifc reads it, from tests/support/ifc_validate.js (see there): {schema,
/// counts, elements, storey_elements}. Fails the calling test and returns null when node or the
/// script fails.
nlohmann::json validate_ifc(const std::filesystem::path& ifc);

/// The IFC file as IFC++'s ReaderSTEP reads it, from build/tests/ifcpp_read (see there):
/// {errors, warnings, entities, counts, messages}. Fails the calling test and returns null when the
/// program fails.
nlohmann::json read_ifc_with_ifcpp(const std::filesystem::path& ifc);

/// The workbook as openpyxl reads it, from tests/support/xlsx_check.py.
nlohmann::json read_xlsx(const std::filesystem::path& xlsx);

/// A PDF's page count, blank pages and the smallest and largest text size in points, from
/// tests/support/pdf_text_sizes.py (poppler's pdfinfo and pdftotext, the content streams' Tf sizes).
nlohmann::json read_pdf_text_sizes(const std::filesystem::path& pdf);

/// The report's embedded figures (and a screenshot's colour count), from
/// tests/support/export_report_check.py.
nlohmann::json read_report(const std::filesystem::path& html, const std::filesystem::path& png = {});

/// The DOM of sweep.html as headless Chromium built it (its --dump-dom output, saved to `dom`),
/// from tests/support/sweep_dom_check.py (see there): {rows, plots, scripts}.
nlohmann::json read_sweep_dom(const std::filesystem::path& dom);

/// Whether `chromium` is on PATH.
bool chromium_installed();

/// A headless Chromium command line ending in `arguments` (already shell-quoted): a profile folder
/// of its own under `profile`, so that runs in parallel share nothing, no network services, and a
/// time limit, so that a hung browser fails the test instead of the suite.
std::string headless_chromium(const std::filesystem::path& profile, const std::string& arguments);

/// A file's bytes ("" when missing).
std::string file_bytes(const std::filesystem::path& path);

/// Single-quoted for the shell.
std::string shell_quote(const std::string& text);

}  // namespace tessella::testing
