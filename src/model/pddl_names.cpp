#include "src/model/pddl_names.h"

namespace foonkb {

std::string pddl_symbol(std::string_view label, std::string_view prefix) {
  std::string name;
  bool gap = false;
  for (char c : label) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-';
    if (!keep) {
      gap = !name.empty();
      continue;
    }
    if (gap) name += '_';
    gap = false;
    name += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  }
  if (name.empty() || !(name[0] >= 'a' && name[0] <= 'z')) name = std::string(prefix) + (name.empty() ? "" : "_") + name;
  return name;
}

PddlNames::PddlNames(std::string prefix) : prefix_(std::move(prefix)) {
  for (const char* word : {"and", "or", "not", "imply", "exists", "forall", "when", "either", "object", "define",
                           "domain", "problem", "increase", "decrease", "at", "over", "start", "end", "all"})
    reserve(word);
}

const std::string& PddlNames::name(const std::string& key, std::string_view spelling) {
  if (auto found = by_label_.find(key); found != by_label_.end()) return found->second;
  const std::string base = pddl_symbol(spelling, prefix_);
  std::string candidate = base;
  for (int n = 2; taken_.count(candidate); ++n) candidate = base + "_" + std::to_string(n);
  taken_.emplace(candidate, key);
  return by_label_.emplace(key, candidate).first->second;
}

}  // namespace foonkb
