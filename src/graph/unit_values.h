// Conversions between the two shapes the universe takes: a Universe (dense, de-duplicated, what the
// graph layer walks) and a Recipe (FunctionalUnit values in order, what importers produce and the
// FOON writers read). They let every exporter work on the whole universe, one recipe or one task tree.
#pragma once

#include "src/graph/task_tree.h"
#include "src/model/foon.h"
#include "src/model/universe.h"

namespace foonkb {

// The recipe's distinct object nodes and units (by canonical key), with the recipe as the one
// UniverseRecipe; outputs carrying a category tag become its goals. Ids are 0 (not stored).
Universe universe_of(const Recipe& recipe);

// Every unit of the universe in index order, as a Recipe named `name`. An output that is some
// recipe's goal carries that recipe's category tag.
Recipe recipe_of(const Universe& universe, const std::string& name = "universe");

// The tree's units in its executable order, named after its goal.
Recipe recipe_of(const Universe& universe, const TaskTree& tree);

}  // namespace foonkb
