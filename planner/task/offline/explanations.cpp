#include "planner/task/offline/explanations.h"

#include <algorithm>

#include "planner/task/offline/problem.h"

namespace foonkb::task::offline {

std::string join(const std::vector<std::string>& items, std::string_view separator) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : std::string(separator)) + item;
  return text;
}

std::string scene_name(const Problem& problem, size_t compiled) {
  const TargetScene& scene = problem.targets.scenes[problem.scenes[compiled].index];
  return "scene " + std::to_string(problem.scenes[compiled].index + 1) + " (" +
         (scene.description.empty() ? scene.subtitle : scene.description) + ")";
}

std::vector<std::string> unmet(const Problem& problem, const WorldState& state, size_t scene) {
  const World& world = problem.world;
  std::vector<std::string> result;
  for (const CompiledScene& compiled : problem.scenes) {
    if (compiled.index != scene) continue;
    for (const Check& check : compiled.checks) {
      if (holds(world, state, check)) continue;
      std::string actual;
      switch (check.attribute) {
        case AttributeCode::Place: actual = "is in " + world.name(world.place(state, check.entity)); break;
        case AttributeCode::Holding: {
          EntityId held = world.holding(state, check.entity);
          actual = held == kNoEntity ? "is empty" : "holds " + world.name(held);
          break;
        }
        case AttributeCode::Declared:
          actual = "is " + world.value_name(check.declared, world.value(state, check.entity, check.declared));
          break;
        default: {
          std::vector<std::string> inside;
          for (EntityId id : world.contents(state, check.entity)) inside.push_back(world.name(id));
          actual = "holds {" + join(inside, ", ") + "}";
        }
      }
      result.push_back(check.text + " wanted; it " + actual);
    }
  }
  return result;
}

bool explain_unreachable(const Problem& problem, const WorldState& start, size_t first, PlanResult& result) {
  const World& world = problem.world;
  for (size_t s = first; s < problem.scenes.size(); ++s)
    for (const ObjectGoal& goal : problem.scenes[s].goals) {
      if (goal.distance[problem.relaxation.abstract_node(start, goal.object)] != kFar) continue;
      const EntityId entity = static_cast<EntityId>(world.first_object() + goal.object);
      std::vector<std::string> wanted, now;
      for (const Check& check : problem.scenes[s].checks) {
        if (check.entity == entity) wanted.push_back(check.text);
        if (check.attribute == AttributeCode::Contents &&
            std::find(check.members.begin(), check.members.end(), entity) != check.members.end())
          wanted.push_back(world.name(entity) + " in " + world.name(check.entity));
      }
      now.push_back("in " + world.name(world.place(start, entity)));
      for (size_t a = 0; a < world.library().attributes().size(); ++a)
        now.push_back(world.library().attributes()[a].name + " " + world.value_name(a, world.value(start, entity, a)));
      result.status = PlanStatus::NoPlan;
      result.failed_scene = static_cast<int>(problem.scenes[s].index + 1);
      result.reason = scene_name(problem, s) + ": target " + join(wanted, ", ") + " is unreachable: no sequence of the " +
                      "library's motions leads " + world.name(entity) + " there from where it is now (" +
                      join(now, ", ") + ")";
      return true;
    }
  return false;
}

std::string explain_stuck(const Problem& problem, size_t stuck, const WorldState* closest, bool limit_reached,
                          size_t expansions) {
  const std::string misses = closest ? join(unmet(problem, *closest, problem.scenes[stuck].index), "; ") : "";
  return scene_name(problem, stuck) + ": targets unreachable " +
         (limit_reached ? "within the search limit of " + std::to_string(problem.settings.max_expansions) + " states in all"
                        : "from every state that satisfies the scenes before it (" + std::to_string(expansions) +
                              " states searched)") +
         (misses.empty() ? "" : "; the closest state misses: " + misses);
}

}  // namespace foonkb::task::offline
