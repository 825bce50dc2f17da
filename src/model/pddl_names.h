// PDDL names for labels: "olive oil" -> olive_oil, "Turn on" -> turn_on. PDDL wants a letter first,
// then letters, digits, '-' or '_', compared without case; a label is lower-cased, every other run
// of characters becomes one '_', and a name that would start with a digit (or be empty) gets a
// prefix. PddlNames keeps the mapping one-to-one within a file: a second label with the same name
// gets a numbered one (bowl_2).
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>

namespace foonkb {

// The PDDL name of one label, without regard to other labels; `prefix` leads a name that does not
// start with a letter.
std::string pddl_symbol(std::string_view label, std::string_view prefix = "x");

class PddlNames {
 public:
  // PDDL's own words (and, not, either, object ...) are taken from the start.
  explicit PddlNames(std::string prefix = "x");
  // The name of `label`: the same label always gets the same name, two labels never one.
  const std::string& name(const std::string& label) { return name(label, label); }
  // The same for a thing known by `key` and named after `spelling` (one label in two vocabularies).
  const std::string& name(const std::string& key, std::string_view spelling);
  // Marks `name` taken (a keyword or a name another vocabulary of the file uses).
  void reserve(const std::string& name) { taken_.emplace(name, std::string()); }

 private:
  std::string prefix_;
  std::unordered_map<std::string, std::string> by_label_;
  std::unordered_map<std::string, std::string> taken_;  // name -> its label
};

}  // namespace foonkb
