#include "src/graph/unit_values.h"

#include <unordered_map>

#include "src/model/identity.h"

namespace foonkb {
namespace {

// Category tag per goal object node of any recipe (the first recipe naming it wins).
std::unordered_map<size_t, std::string> goal_tags(const Universe& universe) {
  std::unordered_map<size_t, std::string> tags;
  for (const UniverseRecipe& recipe : universe.recipes)
    for (const RecipeGoal& goal : recipe.goals) tags.emplace(goal.object, goal.category_tag);
  return tags;
}

Recipe units_as_recipe(const Universe& universe, const std::vector<size_t>& units, Source source) {
  const std::unordered_map<size_t, std::string> tags = goal_tags(universe);
  Recipe recipe{std::move(source)};
  recipe.units.reserve(units.size());
  for (size_t unit_index : units) {
    const UniverseUnit& unit = universe.units[unit_index];
    FunctionalUnit values{.motion = unit.motion, .motion_foon_id = unit.motion_foon_id};
    for (const UnitEdge& input : unit.inputs) values.inputs.push_back({universe.objects[input.object], input.in_motion});
    for (const UnitEdge& output : unit.outputs) {
      UnitObject object{universe.objects[output.object], output.in_motion};
      if (auto tag = tags.find(output.object); tag != tags.end()) object.category_tag = tag->second;
      values.outputs.push_back(std::move(object));
    }
    recipe.units.push_back({std::move(values), UnitSpan{.position = static_cast<int>(recipe.units.size())}});
  }
  return recipe;
}

}  // namespace

Universe universe_of(const Recipe& recipe) {
  Universe universe;
  UniverseRecipe& only = universe.recipes.emplace_back();
  only.kind = recipe.source.kind;
  only.name = recipe.source.name;
  std::unordered_map<std::string, size_t> object_index, unit_index;
  auto object_of = [&](const UnitObject& object) {  // `object` canonical
    auto [found, inserted] = object_index.emplace(object_key(object.node), universe.objects.size());
    if (inserted) {
      universe.objects.push_back(object.node);
      universe.object_ids.push_back(0);
    }
    return found->second;
  };
  for (const UnitOccurrence& occurrence : recipe.units) {
    FunctionalUnit unit = occurrence.unit;
    canonicalize(unit);
    auto [found, inserted] = unit_index.emplace(unit_key(unit), universe.units.size());
    if (inserted) {
      UniverseUnit& added = universe.units.emplace_back(UniverseUnit{.motion = unit.motion, .motion_foon_id = unit.motion_foon_id});
      for (const UnitObject& input : unit.inputs) added.inputs.push_back({object_of(input), input.in_motion});
      for (const UnitObject& output : unit.outputs) {
        const size_t object = object_of(output);
        added.outputs.push_back({object, output.in_motion});
        if (output.category_tag) only.goals.push_back({object, *output.category_tag});
      }
    }
    only.units.push_back(found->second);
  }
  return universe;
}

Recipe recipe_of(const Universe& universe, const std::string& name) {
  std::vector<size_t> units(universe.units.size());
  for (size_t i = 0; i < units.size(); ++i) units[i] = i;
  return units_as_recipe(universe, units, Source{.kind = "universe", .name = name});
}

Recipe recipe_of(const Universe& universe, const TaskTree& tree) {
  return units_as_recipe(universe, tree.units,
                         Source{.kind = "task-tree", .name = "tree for " + object_key(universe.objects[tree.goal])});
}

}  // namespace foonkb
