#include "package/read_project_file.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "io/iso_date.h"

namespace tessella {

namespace {

constexpr const char* known_keys =
    "project, client, drawing_prefix, revision, date, status, drawn_by, checked_by, glass_makeup, revisions";

// revisions[i]: {revision, date, description}, every key a string, the date YYYY-MM-DD.
Revision read_revision(const std::string& path, const nlohmann::json& entry, size_t i) {
  const std::string where = path + ": revisions[" + std::to_string(i) + "]";
  if (!entry.is_object()) throw InvalidInput(where + " must be an object {revision, date, description}");
  Revision revision;
  const std::pair<const char*, std::string*> keys[] = {
      {"revision", &revision.revision}, {"date", &revision.date}, {"description", &revision.description}};
  for (const auto& [key, value] : entry.items()) {
    std::string* field = nullptr;
    for (const auto& [name, target] : keys)
      if (key == name) field = target;
    if (!field) throw InvalidInput(where + ": unknown key '" + key + "' (known: revision, date, description)");
    if (!value.is_string()) throw InvalidInput(where + ": '" + key + "' must be a string");
    *field = value.get<std::string>();
  }
  for (const auto& [name, target] : keys)
    if (!entry.contains(name)) throw InvalidInput(where + ": '" + name + "' is missing");
  if (!is_iso_date(revision.date))
    throw InvalidInput(where + ": date '" + revision.date + "' must be YYYY-MM-DD");
  return revision;
}

}  // namespace

ProjectFile read_project_file(const std::filesystem::path& path) {
  // A regular file of bounded size: /dev/zero or a FIFO would be read for ever.
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) throw InvalidInput(path.string() + ": the project file does not exist");
  if (!std::filesystem::is_regular_file(status))
    throw InvalidInput(path.string() + ": the project file must be a regular file (a JSON object)");
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  if (error || bytes > kMaxProjectFileBytes)
    throw InvalidInput(path.string() + ": the project file is larger than " + std::to_string(kMaxProjectFileBytes / 1024) +
                       " KiB; it holds title-block facts only");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path.string() + ": cannot read the project file");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json json = nlohmann::json::parse(text.str(), nullptr, false);
  if (json.is_discarded() || !json.is_object())
    throw InvalidInput(path.string() + ": the project file must be one JSON object");
  ProjectFile file;
  const std::pair<const char*, std::optional<std::string>*> keys[] = {
      {"project", &file.project},       {"client", &file.client},     {"drawing_prefix", &file.drawing_prefix},
      {"revision", &file.revision},     {"date", &file.date},         {"status", &file.status},
      {"drawn_by", &file.drawn_by},     {"checked_by", &file.checked_by}, {"glass_makeup", &file.glass_makeup}};
  for (const auto& [key, value] : json.items()) {
    if (key == "revisions") {
      if (!value.is_array()) throw InvalidInput(path.string() + ": 'revisions' must be a list of {revision, date, description}");
      for (size_t i = 0; i < value.size(); ++i) file.revisions.push_back(read_revision(path.string(), value[i], i));
      continue;
    }
    std::optional<std::string>* field = nullptr;
    for (const auto& [name, target] : keys)
      if (key == name) field = target;
    if (!field) throw InvalidInput(path.string() + ": unknown key '" + key + "' (known: " + known_keys + ")");
    if (!value.is_string()) throw InvalidInput(path.string() + ": '" + key + "' must be a string");
    *field = value.get<std::string>();
  }
  if (file.date && !is_iso_date(*file.date))
    throw InvalidInput(path.string() + ": date '" + *file.date + "' must be YYYY-MM-DD");
  return file;
}

}  // namespace tessella
