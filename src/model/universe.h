// Universe: the whole knowledge base as plain values, dense and index-based, as the graph layer
// loads it. Indices point into the vectors of the same Universe; ids are the store's row ids.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "src/model/foon.h"

namespace foonkb {

struct UnitEdge {
  size_t object = 0;  // index into Universe::objects
  bool in_motion = false;
};

struct UniverseUnit {
  int64_t id = 0;
  std::string motion;
  std::vector<UnitEdge> inputs, outputs;
  int motion_foon_id = -1;  // attribute: the dataset's M id
};

struct RecipeGoal {
  size_t object = 0;  // index into Universe::objects
  std::string category_tag;
};

// One source with its units in source order (indices into Universe::units; a unit may repeat).
struct UniverseRecipe {
  int64_t id = 0;
  std::string kind, name;
  std::vector<size_t> units;
  std::vector<RecipeGoal> goals;
};

struct Universe {
  std::vector<int64_t> object_ids;  // parallel to objects
  std::vector<ObjectNode> objects;  // canonical
  std::vector<UniverseUnit> units;
  std::vector<UniverseRecipe> recipes;
};

}  // namespace foonkb
