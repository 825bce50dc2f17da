// GraphML writer, in the layout of boost::write_graphml over the UniverseGraph. Node keys: kind (object|motion),
// label, states ("; "-separated, in the state syntax), ingredients and related (", "-separated, from
// the states), category_tag (goals only). Edge keys: kind (input|output), in_motion (boolean).
// Node ids are n<vertex>: object nodes first, then units, in universe order; edges unit by unit,
// inputs before outputs.
#pragma once

#include <ostream>

#include "src/model/universe.h"

namespace foonkb {

void write_graphml(std::ostream& out, const Universe& universe);

}  // namespace foonkb
