// synthetic_corpus: a universe N times the corpus for benchmarks, deterministic. Copy 0 is the
// corpus itself; copy k > 0 renames every object label (also ingredients and related objects)
// "label#k", except the shared labels -- those used by at least `shared_min_recipes` recipes
// (bowl, knife, stove, salt...) -- so the copies are cross-linked through the common objects
// and any unit made only of shared objects is one unit in all copies. Motions are not renamed.
#pragma once

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "src/model/foon.h"
#include "src/model/identity.h"

namespace foonkb::bench {

inline std::set<std::string> shared_labels(const std::vector<Recipe>& corpus, size_t shared_min_recipes) {
  std::map<std::string, size_t> recipes_using;
  for (const Recipe& recipe : corpus)
    for (const std::string& label : object_labels(recipe)) ++recipes_using[label];
  std::set<std::string> shared;
  for (const auto& [label, count] : recipes_using)
    if (count >= shared_min_recipes) shared.insert(label);
  return shared;
}

// Copy `k` of the corpus (copy 0 is the corpus itself), `shared` from shared_labels().
inline std::vector<Recipe> synthetic_copy(const std::vector<Recipe>& corpus, const std::set<std::string>& shared,
                                          size_t k) {
  std::string suffix = "#";  // built in two steps: GCC 12 warns falsely on "#" + to_string
  suffix += std::to_string(k);
  auto rename = [&](std::string& label) {
    if (k > 0 && !label.empty() && !shared.count(normalize_label(label))) label += suffix;
  };
  std::vector<Recipe> copies = corpus;
  if (k == 0) return copies;
  for (Recipe& copy : copies) {
    copy.source.name += suffix;
    copy.source.content_hash += suffix;  // a different source for the store
    for (UnitOccurrence& occurrence : copy.units)
      for (auto* side : {&occurrence.unit.inputs, &occurrence.unit.outputs})
        for (UnitObject& object : *side) {
          rename(object.node.label);
          for (State& state : object.node.states) {
            rename(state.related);
            for (std::string& ingredient : state.ingredients) rename(ingredient);
          }
        }
  }
  return copies;
}

// All `copies` copies at once (small multiples; a benchmark of x1000 should go copy by copy).
inline std::vector<Recipe> synthetic_corpus(const std::vector<Recipe>& corpus, size_t copies,
                                            size_t shared_min_recipes = 10) {
  const std::set<std::string> shared = shared_labels(corpus, shared_min_recipes);
  std::vector<Recipe> result;
  result.reserve(corpus.size() * copies);
  for (size_t k = 0; k < copies; ++k)
    for (Recipe& recipe : synthetic_copy(corpus, shared, k)) result.push_back(std::move(recipe));
  return result;
}

}  // namespace foonkb::bench
