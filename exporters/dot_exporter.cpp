#include "exporters/dot_exporter.h"

#include <unordered_set>

#include "src/graph/state_syntax.h"

namespace foonkb {
namespace {

// A DOT double-quoted string: quotes and backslashes escaped, line breaks as DOT's \n.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + '"';
}

std::string object_label(const ObjectNode& node) {
  std::string label = node.label;
  for (const State& state : node.states) label += '\n' + state_text(state);
  return label;
}

}  // namespace

void write_dot(std::ostream& out, const Universe& universe, const std::string& title) {
  std::unordered_set<size_t> goals;
  for (const UniverseRecipe& recipe : universe.recipes)
    for (const RecipeGoal& goal : recipe.goals) goals.insert(goal.object);

  out << "digraph foon {\n"
      << "  graph [label=" << quoted(title) << ", labelloc=t, rankdir=TB];\n"
      << "  node [fontsize=11];\n";
  for (size_t object = 0; object < universe.objects.size(); ++object)
    out << "  o" << object << " [shape=ellipse, label=" << quoted(object_label(universe.objects[object]))
        << (goals.contains(object) ? ", peripheries=2" : "") << "];\n";
  for (size_t unit = 0; unit < universe.units.size(); ++unit) {
    const UniverseUnit& values = universe.units[unit];
    out << "  u" << unit << " [shape=box, style=\"rounded,filled\", fillcolor=\"#dde7f3\", label="
        << quoted(values.motion) << "];\n";
    for (const UnitEdge& input : values.inputs)
      out << "  o" << input.object << " -> u" << unit << (input.in_motion ? " [style=bold]" : "") << ";\n";
    for (const UnitEdge& output : values.outputs)
      out << "  u" << unit << " -> o" << output.object << (output.in_motion ? " [style=bold]" : "") << ";\n";
  }
  out << "}\n";
}

}  // namespace foonkb
