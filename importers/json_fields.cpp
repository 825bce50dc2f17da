#include "importers/json_fields.h"

namespace foonkb::json_fields {

const nlohmann::json& member(const nlohmann::json& object, const char* key) {
  static const nlohmann::json null;
  auto found = object.find(key);
  return found == object.end() ? null : *found;
}

std::string checked_label(std::string text, LabelRole role, const std::string& path) {
  if (auto problem = label_problem(text, role)) throw BadField{path, "expected a label the FOON formats can hold, found " + *problem};
  return text;
}

}  // namespace foonkb::json_fields
