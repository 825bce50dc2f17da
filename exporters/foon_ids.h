// What the two FOON writers (text and the reference's JSON) share: the dataset ids they write and
// the source links of a recipe.
// Ids are the values' own foon_id; a value without one gets its label's id elsewhere in the recipe,
// else a new id that is the same for every value of that label, counted up from above both the
// recipe's largest id and `next` (the knowledge base's first free id), so that no id written means
// something else in the corpus.
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include "src/model/foon.h"

namespace foonkb {

class FoonIds {
 public:
  FoonIds(const Recipe& recipe, const NextFoonIds& next);
  int object(const ObjectNode& node) { return objects_.of(node.label, node.foon_id); }
  int state(const State& state) { return states_.of(state.label, state.foon_id); }
  int motion(const FunctionalUnit& unit) { return motions_.of(unit.motion, unit.motion_foon_id); }

 private:
  class Vocabulary {
   public:
    explicit Vocabulary(int next) : next_(next) {}
    void learn(const std::string& label, int id);
    int of(const std::string& label, int id);

   private:
    std::unordered_map<std::string, int> by_label_;
    int next_;
  };
  Vocabulary objects_, states_, motions_;
};

// The links a FOON file's "# Source:" lines gave (the "sources" list of the source's details).
std::vector<std::string> source_links(const Source& source);

// A motion's start or end time as the FOON formats write it: as it was read, "Assumed" when absent.
inline std::string foon_time(const std::string& raw) { return raw.empty() ? "Assumed" : raw; }

}  // namespace foonkb
