#include "exporters/foon_text_exporter.h"

#include <algorithm>
#include <functional>
#include <unordered_map>

namespace foonkb {
namespace {

// One vocabulary's ids: the value's own id when known, else the label's stable id.
class Ids {
 public:
  void learn(const std::string& label, int id) {
    if (id < 0) return;
    by_label_.emplace(label, id);
    next_ = std::max(next_, id + 1);
  }
  int of(const std::string& label, int id) {
    if (id >= 0) return id;
    auto [found, inserted] = by_label_.emplace(label, next_);
    if (inserted) ++next_;
    return found->second;
  }

 private:
  std::unordered_map<std::string, int> by_label_;
  int next_ = 0;
};

struct Vocabularies {
  Ids objects, states, motions;
};

void for_each_object(const Recipe& recipe, const std::function<void(const UnitObject&)>& visit) {
  for (const UnitOccurrence& occurrence : recipe.units) {
    for (const UnitObject& object : occurrence.unit.inputs) visit(object);
    for (const UnitObject& object : occurrence.unit.outputs) visit(object);
  }
}

void write_object(std::ostream& out, const UnitObject& object, Vocabularies& ids) {
  out << 'O' << ids.objects.of(object.node.label, object.node.foon_id) << '\t' << object.node.label << '\t'
      << (object.in_motion ? 1 : 0);
  if (object.category_tag) out << '\t' << *object.category_tag;
  out << '\n';
  for (const State& state : object.node.states) {
    out << 'S' << ids.states.of(state.label, state.foon_id) << '\t' << state.label;
    if (!state.ingredients.empty()) {
      out << "\t{";
      for (size_t i = 0; i < state.ingredients.size(); ++i) out << (i ? ", " : "") << state.ingredients[i];
      out << '}';
    }
    if (!state.related.empty()) out << "\t[" << state.related << ']';
    out << '\n';
  }
}

std::string time_text(const std::string& raw) { return raw.empty() ? "Assumed" : raw; }

}  // namespace

void write_foon_text(std::ostream& out, const Recipe& recipe) {
  Vocabularies ids;
  for_each_object(recipe, [&](const UnitObject& object) {
    ids.objects.learn(object.node.label, object.node.foon_id);
    for (const State& state : object.node.states) ids.states.learn(state.label, state.foon_id);
  });
  for (const UnitOccurrence& occurrence : recipe.units)
    ids.motions.learn(occurrence.unit.motion, occurrence.unit.motion_foon_id);

  for (const UnitOccurrence& occurrence : recipe.units) {
    const FunctionalUnit& unit = occurrence.unit;
    for (const UnitObject& input : unit.inputs) write_object(out, input, ids);
    out << 'M' << ids.motions.of(unit.motion, unit.motion_foon_id) << '\t' << unit.motion << '\t'
        << time_text(occurrence.span.start_raw) << '\t' << time_text(occurrence.span.end_raw) << '\n';
    for (const UnitObject& output : unit.outputs) write_object(out, output, ids);
    out << "//\n";
  }
}

}  // namespace foonkb
