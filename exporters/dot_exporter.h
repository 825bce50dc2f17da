// DOT writer: a universe (or one recipe or task tree, converted with src/graph/unit_values.h) as a
// Graphviz digraph that `dot -Tsvg` renders. Object nodes are ellipses labelled with their states
// (a goal has a double border); functional units are boxes labelled with their motion; edges run
// input -> unit -> output, bold where the object is in motion.
#pragma once

#include <ostream>
#include <string>

#include "src/model/universe.h"

namespace foonkb {

void write_dot(std::ostream& out, const Universe& universe, const std::string& title);

}  // namespace foonkb
