#include "exporters/foon_text_exporter.h"

#include "exporters/foon_ids.h"

namespace foonkb {
namespace {

void write_object(std::ostream& out, const UnitObject& object, FoonIds& ids) {
  out << 'O' << ids.object(object.node) << '\t' << object.node.label << '\t' << (object.in_motion ? 1 : 0);
  if (object.category_tag) out << '\t' << *object.category_tag;
  out << '\n';
  for (const State& state : object.node.states) {
    out << 'S' << ids.state(state) << '\t' << state.label;
    if (!state.ingredients.empty()) {
      out << "\t{";
      for (size_t i = 0; i < state.ingredients.size(); ++i) out << (i ? "," : "") << state.ingredients[i];
      out << '}';
    }
    if (!state.related.empty()) out << "\t[" << state.related << ']';
    out << '\n';
  }
}

}  // namespace

void write_foon_text(std::ostream& out, const Recipe& recipe, const NextFoonIds& next) {
  FoonIds ids(recipe, next);
  const std::vector<std::string> links = source_links(recipe.source);
  for (const std::string& link : links) out << "# Source:\t" << link << '\n';
  if (!links.empty()) out << "//\n";
  for (const UnitOccurrence& occurrence : recipe.units) {
    const FunctionalUnit& unit = occurrence.unit;
    for (const UnitObject& input : unit.inputs) write_object(out, input, ids);
    out << 'M' << ids.motion(unit) << '\t' << unit.motion << '\t' << foon_time(occurrence.span.start_raw) << '\t'
        << foon_time(occurrence.span.end_raw) << '\n';
    for (const UnitObject& output : unit.outputs) write_object(out, output, ids);
    out << "//\n";
  }
}

}  // namespace foonkb
