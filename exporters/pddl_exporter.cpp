#include "exporters/pddl_exporter.h"

#include <set>
#include <sstream>
#include <unordered_set>

#include "src/model/identity.h"
#include "src/model/pddl_names.h"
#include "src/model/text.h"

namespace foonkb {
namespace {

// Facts in first-seen order, each once.
class Facts {
 public:
  void add(const std::string& fact) {
    if (seen_.insert(fact).second) list_.push_back(fact);
  }
  void add(const Facts& other) {
    for (const std::string& fact : other.list()) add(fact);
  }
  bool contains(const std::string& fact) const { return seen_.count(fact) > 0; }
  const std::vector<std::string>& list() const { return list_; }

 private:
  std::unordered_set<std::string> seen_;
  std::vector<std::string> list_;
};

class Vocabulary {
 public:
  // The facts an object node states, one per state (a binary state one per related object or ingredient).
  Facts facts(const ObjectNode& node) {
    Facts facts;
    const std::string& self = objects_.name(node.label);
    for (const State& state : node.states) {
      if (state.related.empty() && state.ingredients.empty()) {
        facts.add("(" + predicate("is-" + state.label, 1) + " " + self + ")");
        continue;
      }
      const std::string& binary = predicate(state.label, 2);
      if (!state.related.empty()) facts.add("(" + binary + " " + self + " " + objects_.name(state.related) + ")");
      for (const std::string& ingredient : state.ingredients)
        facts.add("(" + binary + " " + self + " " + objects_.name(ingredient) + ")");
    }
    return facts;
  }
  const std::string& action(const std::string& motion, size_t position) {
    return actions_.name(motion + " " + std::to_string(position));
  }
  const std::vector<std::string>& object_names() const { return object_order_; }
  const std::vector<std::pair<std::string, int>>& predicate_list() const { return predicate_order_; }
  void note_objects(const ObjectNode& node) {
    note(node.label);
    for (const State& state : node.states) {
      if (!state.related.empty()) note(state.related);
      for (const std::string& ingredient : state.ingredients) note(ingredient);
    }
  }

 private:
  void note(const std::string& label) {
    const std::string& name = objects_.name(label);
    if (noted_.insert(name).second) object_order_.push_back(name);
  }
  const std::string& predicate(const std::string& label, int arity) {
    const std::string& name = predicates_.name(std::to_string(arity) + label, label);
    if (declared_.insert(name).second) predicate_order_.emplace_back(name, arity);
    return name;
  }

  PddlNames objects_{"o"}, predicates_{"p"}, actions_{"m"};
  std::unordered_set<std::string> noted_, declared_;
  std::vector<std::string> object_order_;
  std::vector<std::pair<std::string, int>> predicate_order_;
};

std::string node_key(ObjectNode node) {
  canonicalize(node);
  return object_key(node);
}

std::string fact_list(const std::vector<std::string>& facts, const std::string& indent) {
  std::string text;
  for (const std::string& fact : facts) text += "\n" + indent + fact;
  return text;
}

std::string describe(const FunctionalUnit& unit) {
  std::vector<std::string> inputs, outputs;
  for (const UnitObject& input : unit.inputs) inputs.push_back(input.node.label);
  for (const UnitObject& output : unit.outputs) outputs.push_back(output.node.label);
  return join(inputs, ", ") + " -> " + unit.motion + " -> " + join(outputs, ", ");
}

}  // namespace

FoonPddl foon_pddl(const Recipe& recipe, const std::string& name) {
  Vocabulary names;
  std::set<std::string> taken;  // object keys some unit takes in
  for (const UnitOccurrence& occurrence : recipe.units) {
    for (const UnitObject& input : occurrence.unit.inputs) {
      taken.insert(node_key(input.node));
      names.note_objects(input.node);
    }
    for (const UnitObject& output : occurrence.unit.outputs) names.note_objects(output.node);
  }

  std::string actions;
  Facts initial, goal;
  std::set<std::string> made;  // object keys the units so far output
  for (size_t u = 0; u < recipe.units.size(); ++u) {
    const FunctionalUnit& unit = recipe.units[u].unit;
    Facts before, after, changed;  // changed: the input facts of objects the unit outputs
    std::set<std::string> output_labels;
    for (const UnitObject& output : unit.outputs) {
      after.add(names.facts(output.node));
      output_labels.insert(output.node.label);
    }
    for (const UnitObject& input : unit.inputs) {
      Facts facts = names.facts(input.node);
      before.add(facts);
      if (output_labels.count(input.node.label)) changed.add(facts);
      if (!made.count(node_key(input.node))) initial.add(facts);
    }
    for (const UnitObject& output : unit.outputs) made.insert(node_key(output.node));
    std::vector<std::string> effects;
    for (const std::string& fact : after.list())
      if (!before.contains(fact)) effects.push_back(fact);
    for (const std::string& fact : changed.list())
      if (!after.contains(fact)) effects.push_back("(not " + fact + ")");
    std::ostringstream action;
    action << "  (:action " << names.action(unit.motion, u) << "\n    ; " << describe(unit);
    if (recipe.units[u].span.line > 0) action << " (line " << recipe.units[u].span.line << ")";
    action << "\n    :parameters ()\n    :precondition (and" << fact_list(before.list(), "      ") << ")\n    :effect (and"
           << fact_list(effects, "      ") << "))\n";
    actions += action.str();
  }
  if (!recipe.units.empty()) {
    const FunctionalUnit& last = recipe.units.back().unit;
    for (const UnitObject& output : last.outputs)
      if (!taken.count(node_key(output.node))) goal.add(names.facts(output.node));
    if (goal.list().empty())
      for (const UnitObject& output : last.outputs) goal.add(names.facts(output.node));
  }

  const std::string domain_name = pddl_symbol(name, "recipe");
  std::ostringstream domain;
  domain << "; " << name << " as FOON-to-PDDL actions, one per functional unit; foonkb writes it.\n"
         << "(define (domain " << domain_name << ")\n"
         << "  (:requirements :strips :typing)\n"
         << "  (:constants";
  for (const std::string& object : names.object_names()) domain << "\n    " << object;
  domain << " - object)\n  (:predicates";
  for (const auto& [predicate, arity] : names.predicate_list())
    domain << "\n    (" << predicate << (arity == 1 ? " ?object - object)" : " ?object - object ?other - object)");
  domain << ")\n" << actions << ")\n";

  std::ostringstream problem;
  problem << "; " << name << ": from the objects no unit makes to the goal; foonkb writes it.\n"
          << "(define (problem " << domain_name << "-goal)\n"
          << "  (:domain " << domain_name << ")\n"
          << "  (:init" << fact_list(initial.list(), "    ") << ")\n"
          << "  (:goal (and" << fact_list(goal.list(), "    ") << "))\n)\n";
  return {domain.str(), problem.str()};
}

}  // namespace foonkb
