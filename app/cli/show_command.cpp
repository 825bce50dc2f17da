// foonkb show unit ID | recipe NAME | object ID: one value of the universe in a readable form.
//   unit 42: spread
//     in     bread: sliced, on[plate]
//     in *   knife: clean                 (* = in motion)
//     out    bread: contains{peanut butter}, sliced, on[plate]
#include <iostream>

#include "app/cli/command.h"
#include "app/cli/command_line.h"
#include "app/cli/json_output.h"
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
  auto as_json = std::make_shared<bool>(false);
  command->add_flag("--json", *as_json, "Print one JSON object instead of text");

  auto unit_id = std::make_shared<int64_t>();
  CLI::App* unit = command->add_subcommand("unit", "A functional unit and where it occurs");
  unit->add_option("id", *unit_id, "Unit id (see search, show recipe)")->required();
  unit->callback([&global, unit_id, as_json] {
    const auto stored = Store::open(global.existing_database()).unit(*unit_id);
    if (!stored) throw Error(ErrorKind::NotFound, "no unit " + std::to_string(*unit_id) + " in the universe");
    if (*as_json) {
      Json document = unit_json(stored->unit), occurrences = Json::array();
      for (const auto& [source, span] : stored->occurrences)
        occurrences.push_back({{"source", source}, {"position", span.position + 1}, {"line", span.line},
                               {"start", span.start_raw}, {"end", span.end_raw}});
      document["id"] = stored->id;
      document["occurrences"] = std::move(occurrences);
      print_json(document);
      return;
    }
    print_unit("unit " + std::to_string(stored->id), stored->unit);
    for (const auto& [source, span] : stored->occurrences)
      std::cout << "  occurs in " << source << " " << describe_span(span) << "\n";
  });

  auto recipe_name = std::make_shared<std::string>(), recipe_kind = std::make_shared<std::string>();
  CLI::App* recipe = command->add_subcommand("recipe", "A recipe's units in source order");
  recipe->add_option("name", *recipe_name, "Recipe name (see recipes)")->required();
  recipe->add_option("--kind", *recipe_kind, "The source of this kind when several share the name (foon-text, plan, video, ...)");
  recipe->callback([&global, recipe_name, recipe_kind, as_json] {
    Store store = Store::open(global.existing_database());
    const std::optional<Recipe> found = chosen_recipe(store, *recipe_name, *recipe_kind);
    if (*as_json) {
      Json units = Json::array();
      for (const UnitOccurrence& occurrence : found->units) {
        Json unit = unit_json(occurrence.unit);
        unit["position"] = occurrence.span.position + 1;
        unit["line"] = occurrence.span.line;
        unit["start"] = occurrence.span.start_raw;
        unit["end"] = occurrence.span.end_raw;
        units.push_back(std::move(unit));
      }
      print_json({{"name", found->source.name}, {"kind", found->source.kind}, {"path", found->source.path}, {"units", std::move(units)}});
      return;
    }
    std::cout << "recipe " << found->source.name << " (" << found->source.kind << ", " << found->source.path << ", "
              << found->units.size() << " units)\n";
    for (const UnitOccurrence& occurrence : found->units)
      print_unit(describe_span(occurrence.span), occurrence.unit);
  });

  auto object_id = std::make_shared<int64_t>();
  CLI::App* object = command->add_subcommand("object", "An object node and the units that make or use it");
  object->add_option("id", *object_id, "Object node id")->required();
  object->callback([&global, object_id, as_json] {
    const auto stored = Store::open(global.existing_database()).object(*object_id);
    if (!stored) throw Error(ErrorKind::NotFound, "no object node " + std::to_string(*object_id) + " in the universe");
    if (*as_json) {
      Json document = object_json(stored->node);
      document["id"] = stored->id;
      document["made_by"] = stored->made_by;
      document["used_by"] = stored->used_by;
      print_json(document);
      return;
    }
    std::cout << "object " << stored->id << ": " << describe_object(stored->node) << "\n"
              << "  made by units: " << ids(stored->made_by) << "\n"
              << "  used by units: " << ids(stored->used_by) << "\n";
  });
}

}  // namespace foonkb::cli
