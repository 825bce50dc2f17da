#include "planner/task/physical_form.h"

#include <array>

#include "planner/task/json_input.h"
#include "src/model/identity.h"

namespace foonkb::task {
namespace {

constexpr std::array<std::string_view, 5> kFormNames = {"solid", "liquid", "powder", "granular", "paste"};

}  // namespace

std::string_view form_name(PhysicalForm form) { return kFormNames[static_cast<size_t>(form)]; }

std::optional<PhysicalForm> parse_form(std::string_view name) {
  for (size_t i = 0; i < kFormNames.size(); ++i)
    if (kFormNames[i] == name) return static_cast<PhysicalForm>(i);
  return std::nullopt;
}

std::string with_singular_head(std::string_view label) {
  std::string result(label);
  const size_t head = result.rfind(' ') == std::string::npos ? 0 : result.rfind(' ') + 1;
  const std::string_view word = std::string_view(result).substr(head);
  if (word.size() < 4 || !word.ends_with('s')) return result;
  if (word.ends_with("ss") || word.ends_with("us") || word.ends_with("is")) return result;
  if (word.ends_with("ies")) return result.substr(0, result.size() - 3) + "y";
  if (word.ends_with("oes") || word.ends_with("ches") || word.ends_with("shes") || word.ends_with("xes"))
    return result.substr(0, result.size() - 2);
  return result.substr(0, result.size() - 1);
}

FormTable FormTable::load(const std::filesystem::path& file) {
  const std::string name = file.string();
  return parse(read_json_file(file, "form table"), name);
}

FormTable FormTable::parse(const nlohmann::json& document, const std::string& file) {
  check_schema(document, schemas::forms, file);
  FormTable table;
  table.default_form_ = *parse_form(document["default"].get<std::string>());
  std::map<std::string, std::string, std::less<>> first_path;  // entry -> where it was first given
  for (const auto& [name, labels] : document["forms"].items()) {
    const PhysicalForm form = *parse_form(name);
    for (size_t i = 0; i < labels.size(); ++i) {
      const std::string path = json_path(json_path("/forms", name), i);
      const std::string label = normalize_label(labels[i].get<std::string>());
      if (auto [at, inserted] = first_path.emplace(label, path); !inserted)
        fail(file, path, "'" + label + "' has a form already at " + at->second);
      table.entries_.emplace(label, form);
    }
  }
  return table;
}

FormLookup FormTable::lookup(std::string_view label) const {
  const std::string normalized = normalize_label(label);
  // The whole label first, then ever shorter endings; each also with its head noun in the singular.
  for (size_t start = 0; start != std::string::npos;) {
    const std::string ending = normalized.substr(start);
    for (const std::string& candidate : {ending, with_singular_head(ending)}) {
      if (auto found = entries_.find(candidate); found != entries_.end())
        return FormLookup{found->second, start == 0 && candidate == ending ? FormSource::Entry : FormSource::HeadNoun,
                          candidate};
    }
    const size_t space = normalized.find(' ', start);
    start = space == std::string::npos ? std::string::npos : space + 1;
  }
  return FormLookup{default_form_, FormSource::Default, ""};
}

std::filesystem::path default_forms_path() { return default_data_file("forms.json"); }

}  // namespace foonkb::task
