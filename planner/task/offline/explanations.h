// Explanations: why a plan is missing, in words that name the scene, the target and the state.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "planner/task/offline_planner.h"

namespace foonkb::task::offline {

struct Problem;

std::string join(const std::vector<std::string>& items, std::string_view separator);

// "scene 3 (fry the beef)"; `compiled` indexes Problem::scenes.
std::string scene_name(const Problem& problem, size_t compiled);

// The targets of `scene` (index into Targets::scenes) that `state` misses, in words
// ("onion status cut wanted; it is whole").
std::vector<std::string> unmet(const Problem& problem, const WorldState& state, size_t scene);

// A target of the scenes from `first` on that no sequence of motions can reach from `start`, even
// with everything else ignored: fills result's failed scene and reason and returns true.
bool explain_unreachable(const Problem& problem, const WorldState& start, size_t first, PlanResult& result);

// Why a search stopped short of compiled scene `stuck`: the search limit, or every state searched;
// and what the closest state (none when nothing was searched) misses.
std::string explain_stuck(const Problem& problem, size_t stuck, const WorldState* closest, bool limit_reached,
                          size_t expansions);

}  // namespace foonkb::task::offline
