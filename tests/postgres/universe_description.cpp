#include "tests/postgres/universe_description.h"

#include <catch2/catch.hpp>

#include <sstream>

#include "src/model/identity.h"
#include "tests/support/universes.h"

namespace foonkb::test {
namespace {

std::string span_text(const UnitSpan& span) {
  std::ostringstream out;
  out.precision(17);
  out << span.position << ' ' << span.line << ' ' << span.start_raw << ' ' << span.end_raw << ' ';
  for (const std::optional<double>& seconds : {span.start_seconds, span.end_seconds}) {
    if (seconds)
      out << *seconds << ' ';
    else
      out << "- ";
  }
  return out.str();
}

}  // namespace

std::string description(Store& store) {
  std::ostringstream out;
  const StoreStats stats = store.stats(5);
  out << "stats " << stats.recipes << ' ' << stats.units << ' ' << stats.occurrences << ' ' << stats.object_nodes << ' '
      << stats.objects << ' ' << stats.states << ' ' << stats.motions << '\n';
  for (const LabelCount& top : stats.top_objects) out << "top object " << top.label << ' ' << top.count << '\n';
  for (const LabelCount& top : stats.top_motions) out << "top motion " << top.label << ' ' << top.count << '\n';
  const Universe universe = store.universe();
  const UniverseKeys keys = universe_keys(universe);
  for (const std::string& key : keys.objects) out << "object " << key << '\n';
  for (const std::string& key : keys.units) out << "unit " << key << '\n';
  for (const ObjectNode& node : universe.objects) {
    out << "foon id " << node.label << ' ' << node.foon_id;
    for (const State& state : node.states) out << ' ' << state.label << '=' << state.foon_id;
    out << '\n';
  }
  for (const SourceRecord& record : store.sources()) {
    const Source& source = record.source;
    out << "source " << source.kind << ' ' << source.name << ' ' << source.path << ' ' << source.content_hash << ' '
        << source.details_json << '\n';
    const std::optional<Recipe> recipe = store.recipe(source.name, source.kind);
    REQUIRE(recipe);
    for (size_t i = 0; i < recipe->units.size(); ++i) {
      const UnitOccurrence& occurrence = recipe->units[i];
      out << "  " << unit_key(occurrence.unit) << " @ " << span_text(occurrence.span) << " m" << occurrence.unit.motion_foon_id;
      for (const auto* side : {&occurrence.unit.inputs, &occurrence.unit.outputs})
        for (const UnitObject& object : *side)
          if (object.category_tag) out << " goal " << object_key(object.node) << '=' << *object.category_tag;
      out << '\n';
    }
  }
  for (const RecipeSummary& summary : store.recipes()) {
    out << "recipe " << summary.kind << ' ' << summary.name << ' ' << summary.units;
    for (const std::string& goal : summary.goals) out << ' ' << goal;
    out << '\n';
  }
  const NextFoonIds next = store.next_foon_ids();
  out << "next " << next.object << ' ' << next.state << ' ' << next.motion << '\n';
  for (const char* text : {"onion", "slic", "PEANUT Butter", "50%_off"})
    for (const SearchHit& hit : store.search(text)) out << "hit " << text << ": " << hit.kind << ' ' << hit.text << ' ' << hit.units << '\n';
  return out.str();
}

}  // namespace foonkb::test
