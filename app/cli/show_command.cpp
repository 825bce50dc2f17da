// foonkb show unit ID | recipe NAME | object ID: one value of the universe in a readable form.
//   unit 42: spread
//     in     bread: sliced, on[plate]
//     in *   knife: clean                 (* = in motion)
//     out    bread: contains{peanut butter}, sliced, on[plate]
#include <iostream>

#include "app/cli/command.h"
#include "src/graph/state_syntax.h"
#include "src/model/error.h"
#include "src/store/store.h"

namespace foonkb::cli {
namespace {

std::string describe_object(const ObjectNode& node) {
  std::string text = node.label;
  for (size_t i = 0; i < node.states.size(); ++i) text += (i ? ", " : ": ") + state_text(node.states[i]);
  return text;
}

std::string describe_span(const UnitSpan& span) {
  std::string text = "#" + std::to_string(span.position + 1);
  if (span.line > 0) text += ", line " + std::to_string(span.line);
  if (!span.start_raw.empty() || !span.end_raw.empty()) text += ", " + span.start_raw + " - " + span.end_raw;
  return text;
}

void print_unit(const std::string& title, const FunctionalUnit& unit) {
  std::cout << title << ": " << unit.motion << "\n";
  for (const auto& [role, side] : {std::pair{"in ", &unit.inputs}, {"out", &unit.outputs}})
    for (const UnitObject& object : *side) {
      std::cout << "  " << role << (object.in_motion ? " * " : "   ") << describe_object(object.node);
      if (object.category_tag) std::cout << "   (goal, category " << *object.category_tag << ")";
      std::cout << "\n";
    }
}

std::string ids(const std::vector<int64_t>& values) {
  std::string text;
  for (int64_t value : values) text += (text.empty() ? "" : " ") + std::to_string(value);
  return text.empty() ? "none" : text;
}

}  // namespace

void add_show_command(CLI::App& app, const GlobalOptions& global) {
  CLI::App* command = app.add_subcommand("show", "Show one unit, recipe or object node");
  command->require_subcommand(1);

  auto unit_id = std::make_shared<int64_t>();
  CLI::App* unit = command->add_subcommand("unit", "A functional unit and where it occurs");
  unit->add_option("id", *unit_id, "Unit id (see search, show recipe)")->required();
  unit->callback([&global, unit_id] {
    const auto stored = Store::open(global.database_path()).unit(*unit_id);
    if (!stored) throw Error(ErrorKind::NotFound, "no unit " + std::to_string(*unit_id) + " in the universe");
    print_unit("unit " + std::to_string(stored->id), stored->unit);
    for (const auto& [source, span] : stored->occurrences)
      std::cout << "  occurs in " << source << " " << describe_span(span) << "\n";
  });

  auto recipe_name = std::make_shared<std::string>();
  CLI::App* recipe = command->add_subcommand("recipe", "A recipe's units in source order");
  recipe->add_option("name", *recipe_name, "Recipe name (see recipes)")->required();
  recipe->callback([&global, recipe_name] {
    const auto found = Store::open(global.database_path()).recipe(*recipe_name);
    if (!found) throw Error(ErrorKind::NotFound, "no recipe named '" + *recipe_name + "'");
    std::cout << "recipe " << found->source.name << " (" << found->source.kind << ", " << found->source.path << ", "
              << found->units.size() << " units)\n";
    for (const UnitOccurrence& occurrence : found->units)
      print_unit(describe_span(occurrence.span), occurrence.unit);
  });

  auto object_id = std::make_shared<int64_t>();
  CLI::App* object = command->add_subcommand("object", "An object node and the units that make or use it");
  object->add_option("id", *object_id, "Object node id")->required();
  object->callback([&global, object_id] {
    const auto stored = Store::open(global.database_path()).object(*object_id);
    if (!stored) throw Error(ErrorKind::NotFound, "no object node " + std::to_string(*object_id) + " in the universe");
    std::cout << "object " << stored->id << ": " << describe_object(stored->node) << "\n"
              << "  made by units: " << ids(stored->made_by) << "\n"
              << "  used by units: " << ids(stored->used_by) << "\n";
  });
}

}  // namespace foonkb::cli
