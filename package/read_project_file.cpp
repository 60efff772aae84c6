#include "package/read_project_file.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "io/iso_date.h"

namespace tessella {

ProjectFile read_project_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path.string() + ": cannot read the project file");
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json json = nlohmann::json::parse(text.str(), nullptr, false);
  if (json.is_discarded() || !json.is_object())
    throw InvalidInput(path.string() + ": the project file must be one JSON object");
  ProjectFile file;
  const std::pair<const char*, std::optional<std::string>*> keys[] = {
      {"project", &file.project},     {"client", &file.client},       {"drawing_prefix", &file.drawing_prefix},
      {"revision", &file.revision},   {"date", &file.date},           {"drawn_by", &file.drawn_by},
      {"checked_by", &file.checked_by}, {"glass_makeup", &file.glass_makeup}};
  for (const auto& [key, value] : json.items()) {
    std::optional<std::string>* field = nullptr;
    for (const auto& [name, target] : keys)
      if (key == name) field = target;
    if (!field)
      throw InvalidInput(path.string() + ": unknown key '" + key +
                         "' (known: project, client, drawing_prefix, revision, date, drawn_by, checked_by, "
                         "glass_makeup)");
    if (!value.is_string()) throw InvalidInput(path.string() + ": '" + key + "' must be a string");
    *field = value.get<std::string>();
  }
  if (file.date && !is_iso_date(*file.date))
    throw InvalidInput(path.string() + ": date '" + *file.date + "' must be YYYY-MM-DD");
  return file;
}

}  // namespace tessella
