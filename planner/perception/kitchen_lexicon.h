// kitchen_lexicon: the words a subtitle is grounded in for one kitchen. It starts from the general
// cooking words (data/lexicon.json) and adds
// - the grounding map's motion labels that ground to one motion of the library with an action entry
//   ("sear", "poach" -> Cook), except labels that are object words too ("cream");
// - every object of the kitchen under its own name, with the words of its name in the general
//   words and the grounding map's synonym group ("saucepan" for a pot), and, when no other object
//   of the kitchen shares it, the same for its head noun ("bowl" for a soup bowl).
// General words claimed by a kitchen object are taken from the other entries, so that "bowl" in a
// kitchen with a soup bowl and no bowl is the soup bowl.
#pragma once

#include "planner/task/environment.h"
#include "planner/task/grounding.h"
#include "src/model/lexicon.h"

namespace foonkb::perception {

Lexicon kitchen_lexicon(const Lexicon& words, const task::GroundingMap& grounding, const task::Environment& environment);

// The kitchen objects a lexicon object name stands for: itself when the kitchen has it; else the
// object named by its kind ("soy sauce" -> seasoning); else every object of that kind ("meat" ->
// beef). Empty when none.
std::vector<const task::EnvironmentObject*> kitchen_objects_for(const std::string& name, const Lexicon& lexicon,
                                                               const task::Environment& environment);

}  // namespace foonkb::perception
