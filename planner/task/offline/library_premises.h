// LibraryPremises: what the motion library guarantees that the heuristic's bounds rely on, checked
// once when the planner loads the library. A bound or term whose premise the library breaks is left
// out, so an edited library cannot make the heuristic inadmissible.
#pragma once

#include <cstdint>
#include <vector>

#include "planner/task/world.h"

namespace foonkb::task::offline {

struct LibraryPremises {
  // Per motion of the world: some thing of this kitchen fits each variable's type and fixed use
  // (no ladle, no Scoop). The premises below are over these motions only.
  std::vector<bool> applies;
  // Every motion that moves a container's contents needs the container in a hand (Pour), so a
  // sealed object's container must be picked up: an action none of the object's distances counts.
  bool contents_move_from_hand = true;
  // Contents move only from a hand and nothing goes into a container in a hand (a move into a thing
  // needs a hand to reach it, and nothing held stands in a region): so every pour out of a
  // container after the object went in needs its own pick of that container.
  bool pour_needs_pick = true;
  // Every motion's effects are on one variable (or its contents): then an action pours out of one
  // container at most, and a pour is no stir of other things.
  bool one_variable_a_motion = true;
  // A hand holds one thing: every motion that puts a thing into a hand needs it empty, and only a
  // motion of the held thing itself takes it out. So the puts are at least the picks less the
  // hands empty now.
  bool one_thing_a_hand = true;
  // Per declared attribute, per value: every motion that sets it is a stir (its effects set one
  // value of the contents of a container and move nothing), so an action setting it is no pour,
  // changes no thing alone, and sets no other such value.
  std::vector<std::vector<bool>> stir_value;
  // Per declared attribute, per value: the use of the held tool every motion setting it needs
  // (0: none, or the motions disagree).
  std::vector<std::vector<uint16_t>> tool_use_for_value;
  std::vector<bool> tool_use;  // per use: some value needs a held tool of it

  bool is_tool_use(uint16_t use) const { return use < tool_use.size() && tool_use[use]; }
};

// Over the motions this kitchen can apply: one that needs a thing of a use no thing has is left out.
LibraryPremises check_premises(const World& world);

}  // namespace foonkb::task::offline
