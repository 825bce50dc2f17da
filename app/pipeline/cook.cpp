#include "app/pipeline/cook.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <utility>

#include "app/pipeline/work_files.h"
#include "exporters/output_file.h"
#include "planner/motion/robot_model.h"
#include "planner/motion/segment_chain.h"
#include "planner/task/environment.h"
#include "planner/task/grounding.h"
#include "planner/task/motion_library.h"
#include "planner/task/robot_foon.h"
#include "planner/task/stored_plan.h"
#include "planner/task/validator.h"
#include "planner/task/world.h"
#include "src/graph/state_syntax.h"
#include "src/model/content_hash.h"
#include "src/model/error.h"
#include "src/model/identity.h"

namespace foonkb::pipeline {
namespace {

using nlohmann::ordered_json;

// What a node's states say in the robot's vocabulary.
struct GroundedNode {
  std::optional<std::string> place;                 // canonical label of what holds or supports it
  std::optional<std::vector<std::string>> contents;  // canonical labels ("empty": none)
  std::map<std::string, std::string> declared;       // library attribute -> value
};

// "knife clean (in motion) + bread sliced": a unit side as the tree command prints it.
std::string side_text(const Universe& universe, const std::vector<UnitEdge>& side) {
  std::string text;
  for (const UnitEdge& edge : side)
    text += (text.empty() ? "" : " + ") + object_text(universe.objects[edge.object]) + (edge.in_motion ? " (in motion)" : "");
  return text;
}

// Where a unit came from, for messages: its first occurrence in the store.
struct UnitOrigin {
  std::string file, recipe;
  int line = 0;
  std::string text() const { return recipe + (line ? " line " + std::to_string(line) : ""); }
};

// Does the kitchen say where anything is? Without, there is nothing to plan motions in.
bool has_geometry(const task::Environment& kitchen) {
  for (const task::Region& region : kitchen.regions)
    if (region.center && region.size) return true;
  for (const task::EnvironmentObject& object : kitchen.objects)
    if (object.geometry.shape != task::Geometry::Shape::None) return true;
  return false;
}

class Cook {
 public:
  Cook(const CookRequest& request, const std::filesystem::path& database, Progress& progress)
      : request_(request), database_(database), progress_(progress) {}
  CookReport run();

 private:
  // One batch of consecutive robot units planned together, in the kitchen as it stood before it.
  struct Segment {
    task::Environment kitchen;
    task::Targets targets;
    task::Plan plan;
    std::vector<size_t> steps;  // indices into report_.steps, one a scene
  };

  // How planning a batch of units went.
  struct Attempt {
    enum class Result { Planned, NoTaskPlan, NoMotion } result = Result::Planned;
    std::string failure;  // the task planner's, or the motion layer's for the last round
    size_t unit = 0;      // NoMotion: index into the batch of the unit whose step has no motion
  };

  UnitOrigin origin_of(size_t unit);
  GroundedNode ground(const ObjectNode& node, size_t unit);
  void ground_unit(CookStep& step);
  // The unit's change as targets on the kitchen's objects; `notes` gets what the kitchen cannot show.
  std::vector<task::TargetState> change_of(size_t unit, std::vector<std::string>& notes);
  // The kitchen objects a label stands for: the object itself, or the ingredients a product of an
  // earlier unit was made of; empty for neither.
  std::vector<const task::EnvironmentObject*> stands_for(const std::string& canonical) const;
  // Records the unit's new products (outputs no kitchen object names) as made of its consumed inputs.
  void note_products(size_t unit);
  // The change applied to `kitchen` as if done (a human step's; a robot unit's, to project the
  // kitchen through a batch before it is planned).
  static void apply_to(task::Environment& kitchen, const std::vector<task::TargetState>& change);
  void plan_batch(const std::vector<size_t>& steps, const std::vector<std::vector<task::TargetState>>& changes);
  // Plans, validates and moves the batch as one segment, re-planned with each motion failure as a
  // refusal; commits it (kitchen_, the steps' actions) when every round's work holds.
  Attempt try_plan(const std::vector<size_t>& steps, const std::vector<std::vector<task::TargetState>>& changes);
  // The motion failure of a plan step as a refusal of the task level; none for a motion with no hand.
  std::optional<task::MotionRefusal> refusal_of(const task::PlanStep& action, const std::string& failure) const;
  // The unit that no round moved becomes a human step, its change applied as if done.
  void hand_over_for_motion(size_t step, const std::vector<task::TargetState>& change, const std::string& failure);
  void make_human(CookStep& step, std::string reason);
  std::string script_json() const;
  std::string script_text() const;
  Recipe script_recipe();

  const CookRequest& request_;
  const std::filesystem::path& database_;
  Progress& progress_;
  std::optional<task::MotionLibrary> library_;
  std::optional<task::GroundingMap> grounding_;
  std::unique_ptr<task::TaskPlanner> planner_;
  std::optional<motion::RobotModel> robot_;
  std::optional<motion::SegmentChain> chain_;        // none: no motion planning
  std::optional<UniverseView> view_;
  std::optional<Store> reader_;                      // for the units' origins
  std::map<std::string, std::string> recipe_files_;  // source name -> path
  task::Environment initial_kitchen_;                // as the file has it
  task::Environment kitchen_;                        // as it stands now
  task::Environment projected_;                      // kitchen_ with the changes of the batch so far applied
  std::string kitchen_file_;
  std::vector<std::unique_ptr<Segment>> segments_;   // stable: each World points at its kitchen
  std::vector<int> segment_of_;                      // per report step: its segment, -1 for a human step
  // A product ("egg mixture", "sandwich") -> the canonical labels of the kitchen's ingredients in it.
  std::map<std::string, std::vector<std::string>> made_of_;
  CookReport report_;
};

UnitOrigin Cook::origin_of(size_t unit) {
  UnitOrigin origin;
  if (!reader_) reader_.emplace(Store::open(database_));
  Store& store = *reader_;
  if (const std::optional<StoredUnit> stored = store.unit(view_->universe().units[unit].id);
      stored && !stored->occurrences.empty()) {
    origin.recipe = stored->occurrences.front().first;
    origin.line = stored->occurrences.front().second.line;
  }
  if (recipe_files_.empty())
    for (const RecipeSummary& recipe : store.recipes()) recipe_files_.emplace(recipe.name, recipe.path);
  if (auto found = recipe_files_.find(origin.recipe); found != recipe_files_.end()) origin.file = found->second;
  if (origin.file.empty()) origin.file = origin.recipe;
  return origin;
}

GroundedNode Cook::ground(const ObjectNode& node, size_t unit) {
  GroundedNode grounded;
  for (const State& state : node.states) {
    const std::optional<task::StateGrounding> grounding = grounding_->ground_state(state);
    if (!grounding) {
      const UnitOrigin origin = origin_of(unit);
      throw Error(ErrorKind::BadInput,
                  "the grounding map " + grounding_->file() + " has no decision for the state \"" + state_text(state) +
                      "\" of " + node.label + " (unit " + std::to_string(view_->universe().units[unit].id) + " of " +
                      origin.recipe + ")",
                  Location{.file = origin.file, .line = origin.line});
    }
    if (grounding->ignored() || grounding->values.empty()) continue;
    if (grounding->attribute == "place") {
      if (!grounded.place) grounded.place = grounding->values.front();
    } else if (grounding->attribute == "contents") {
      if (!grounded.contents) grounded.contents.emplace();
      for (const std::string& item : grounding->values)
        if (item != "empty") grounded.contents->push_back(item);
    } else {
      grounded.declared.emplace(grounding->attribute, grounding->values.front());
    }
  }
  if (grounded.contents) std::sort(grounded.contents->begin(), grounded.contents->end());
  return grounded;
}

void Cook::ground_unit(CookStep& step) {
  const UniverseUnit& unit = view_->universe().units[step.unit];
  const std::optional<task::MotionGrounding> motion = grounding_->ground_motion(unit.motion);
  if (!motion) {
    const UnitOrigin origin = origin_of(step.unit);
    throw Error(ErrorKind::BadInput,
                "the grounding map " + grounding_->file() + " has no decision for the motion \"" + unit.motion +
                    "\" (unit " + std::to_string(unit.id) + " of " + origin.recipe + ")",
                Location{.file = origin.file, .line = origin.line});
  }
  // Every state must have a decision, also of the nodes the robot's state cannot show.
  for (const auto* side : {&unit.inputs, &unit.outputs})
    for (const UnitEdge& edge : *side) ground(view_->universe().objects[edge.object], step.unit);
  step.by_robot = motion->by_robot();
  step.robot_motions = motion->robot_motions;
  step.reason = motion->human_reason;
}

std::vector<const task::EnvironmentObject*> Cook::stands_for(const std::string& canonical) const {
  if (const task::EnvironmentObject* object = kitchen_.find_object(canonical)) return {object};
  std::vector<const task::EnvironmentObject*> objects;
  if (auto product = made_of_.find(canonical); product != made_of_.end())
    for (const std::string& name : product->second)
      if (const task::EnvironmentObject* object = kitchen_.find_object(name)) objects.push_back(object);
  return objects;
}

void Cook::note_products(size_t unit_index) {
  const Universe& universe = view_->universe();
  const UniverseUnit& unit = universe.units[unit_index];
  std::set<std::string> outputs;
  for (const UnitEdge& output : unit.outputs) outputs.insert(grounding_->canonical_object(universe.objects[output.object].label));
  // What goes into the product: the ingredients behind the inputs the unit consumes (those that are
  // no output); the containers and tools it works with are not part of it.
  std::set<std::string> constituents;
  for (const UnitEdge& input : unit.inputs) {
    const std::string name = grounding_->canonical_object(universe.objects[input.object].label);
    if (outputs.count(name)) continue;
    for (const task::EnvironmentObject* object : stands_for(name))
      if (object->kind == task::EntityKind::Ingredient) constituents.insert(grounding_->canonical_object(object->name));
  }
  if (constituents.empty()) return;
  for (const std::string& name : outputs) {
    if (kitchen_.find_object(name)) continue;
    std::vector<std::string>& product = made_of_[name];
    product.insert(product.end(), constituents.begin(), constituents.end());
    std::sort(product.begin(), product.end());
    product.erase(std::unique(product.begin(), product.end()), product.end());
  }
}

// The index of `object`'s target in `change`, added when absent: two output nodes may stand for one object.
size_t index_of_target(std::vector<task::TargetState>& change, const std::string& object) {
  for (size_t i = 0; i < change.size(); ++i)
    if (change[i].object == object) return i;
  change.push_back(task::TargetState{object, {}, std::nullopt});
  return change.size() - 1;
}

void set_attribute(task::TargetState& target, const std::string& attribute, const std::string& value) {
  for (const auto& [name, _] : target.attributes)
    if (name == attribute) return;  // the first node that says it decides
  target.attributes.emplace_back(attribute, value);
}

// The change with every non-empty contents target replaced by its items' places in the holder;
// nullopt when it has none.
std::optional<std::vector<task::TargetState>> contents_as_places(const std::vector<task::TargetState>& change) {
  std::vector<task::TargetState> places = change;
  bool relaxed = false;
  for (size_t i = 0; i < places.size(); ++i) {
    if (!places[i].contents || places[i].contents->empty()) continue;
    relaxed = true;
    const std::vector<std::string> items = *std::exchange(places[i].contents, std::nullopt);
    const std::string holder = places[i].object;
    for (const std::string& item : items) set_attribute(places[index_of_target(places, item)], "place", holder);
  }
  std::erase_if(places, [](const task::TargetState& target) { return target.attributes.empty() && !target.contents; });
  if (!relaxed) return std::nullopt;
  return places;
}

std::vector<task::TargetState> Cook::change_of(size_t unit_index, std::vector<std::string>& notes) {
  const Universe& universe = view_->universe();
  const UniverseUnit& unit = universe.units[unit_index];
  // Contents in the kitchen's names, products expanded to what they are made of; nullopt when an item
  // stands for nothing of the kitchen.
  const auto kitchen_contents = [&](const std::vector<std::string>& items,
                                    const std::string& holder) -> std::optional<std::vector<std::string>> {
    std::vector<std::string> contents;
    for (const std::string& item : items) {
      const std::vector<const task::EnvironmentObject*> objects = stands_for(item);
      if (objects.empty()) return std::nullopt;
      for (const task::EnvironmentObject* object : objects)
        if (object->name != holder) contents.push_back(object->name);
    }
    std::sort(contents.begin(), contents.end());
    contents.erase(std::unique(contents.begin(), contents.end()), contents.end());
    return contents;
  };
  std::vector<task::TargetState> change;
  for (const UnitEdge& output : unit.outputs) {
    const ObjectNode& node = universe.objects[output.object];
    const std::string name = grounding_->canonical_object(node.label);
    const std::vector<const task::EnvironmentObject*> objects = stands_for(name);
    if (objects.empty()) {
      notes.push_back(node.label + " is no object of the kitchen and made of none: its states are not the robot's");
      continue;
    }
    const GroundedNode after = ground(node, unit_index);
    GroundedNode before;
    for (const UnitEdge& input : unit.inputs)
      if (grounding_->canonical_object(universe.objects[input.object].label) == name) {
        before = ground(universe.objects[input.object], unit_index);
        break;
      }
    // A product's place and attributes are those of every ingredient in it.
    for (const task::EnvironmentObject* object : objects) {
      // An index, not a reference: a contents item's target may be added to `change` below.
      const size_t target = index_of_target(change, object->name);
      if (after.place && after.place != before.place && *after.place != name &&
          grounding_->canonical_object(object->name) != *after.place) {
        const task::EnvironmentObject* holder = kitchen_.find_object(*after.place);
        if (holder && holder->holds_things()) set_attribute(change[target], "place", holder->name);
        else if (const task::Region* region = kitchen_.find_region(*after.place)) set_attribute(change[target], "place", region->name);
        else notes.push_back(object->name + " in or on " + *after.place + ": that is no container of the kitchen");
      }
      if (after.contents) {
        const std::optional<std::vector<std::string>> now = kitchen_contents(*after.contents, object->name);
        const std::optional<std::vector<std::string>> was =
            before.contents ? kitchen_contents(*before.contents, object->name) : std::optional<std::vector<std::string>>{};
        const std::string contains = object->name + " " + state_text(State{"contains", *after.contents, "", -1});
        if (!now) {
          notes.push_back(contains + ": not all of it is in the kitchen");
        } else if (now != was && objects.size() == 1 && (object->holds_things() || object->kind == task::EntityKind::Ingredient)) {
          // A FOON "contains" lists what the unit is about, not always all there is (the board still
          // holds the carrot when the celery goes on it). When the holder has nothing else by then,
          // the list is all it holds, and exact contents keep the recipe's order of adding things;
          // else each new item's place is the holder. What a food "contains" lies on it (spread, topped).
          bool whole = object->holds_things();
          for (const task::EnvironmentObject& thing : projected_.objects)
            if (normalize_label(thing.place) == normalize_label(object->name) &&
                std::find(now->begin(), now->end(), thing.name) == now->end())
              whole = false;
          if (whole && !change[target].contents) change[target].contents = *now;
          for (const std::string& item : whole ? std::vector<std::string>{} : *now) {
            if (was && std::find(was->begin(), was->end(), item) != was->end()) continue;
            if (!object->holds_things() && kitchen_.find_object(item)->holds_things())
              notes.push_back(contains + ": " + item + " cannot lie on a food");
            else set_attribute(change[index_of_target(change, item)], "place", object->name);
          }
        } else if (now != was) {
          notes.push_back(contains + ": " + (objects.size() == 1 ? object->name + " holds nothing in the kitchen"
                                                                 : name + " is made of several of the kitchen's ingredients"));
        }
      }
      for (const auto& [attribute, value] : after.declared) {
        auto was = before.declared.find(attribute);
        if (was != before.declared.end() && was->second == value) continue;
        const task::AttributeSpec* spec = library_->find_attribute(attribute);
        if (!spec || std::find(spec->values.begin(), spec->values.end(), value) == spec->values.end())
          notes.push_back(object->name + " " + attribute + " " + value + ": not an attribute value of the library");
        else if (!library_->sets_value(spec->name, value))
          notes.push_back(object->name + " " + attribute + " " + value + ": no motion makes it, it describes how it started");
        else set_attribute(change[target], spec->name, value);
      }
    }
  }
  std::erase_if(change, [](const task::TargetState& target) { return target.attributes.empty() && !target.contents; });
  return change;
}

void Cook::apply_to(task::Environment& kitchen, const std::vector<task::TargetState>& change) {
  const auto find = [&](const std::string& name) {
    auto at = std::find_if(kitchen.objects.begin(), kitchen.objects.end(),
                           [&](const task::EnvironmentObject& object) { return normalize_label(object.name) == normalize_label(name); });
    return at == kitchen.objects.end() ? nullptr : &*at;
  };
  // A move that would put a thing inside itself is left out, as a human would not do it either.
  const auto inside = [&](const std::string& holder, const std::string& thing) {
    for (const task::EnvironmentObject* at = find(holder); at; at = find(at->place))
      if (normalize_label(at->name) == normalize_label(thing)) return true;
    return false;
  };
  for (const task::TargetState& target : change) {
    task::EnvironmentObject* object = find(target.object);
    if (!object) continue;
    for (const auto& [attribute, value] : target.attributes) {
      if (attribute != "place") {
        auto at = std::find_if(object->attributes.begin(), object->attributes.end(),
                               [&](const auto& pair) { return pair.first == attribute; });
        if (at != object->attributes.end()) at->second = value;
        else object->attributes.emplace_back(attribute, value);
      } else if (!inside(value, object->name)) {
        object->move_to(value);
      }
    }
    if (target.contents)
      for (const std::string& item : *target.contents)
        if (task::EnvironmentObject* thing = find(item); thing && !inside(object->name, item)) {
          thing->move_to(object->name);
        }
  }
}

void Cook::make_human(CookStep& step, std::string reason) {
  step.by_robot = false;
  step.reason = std::move(reason);
  step.actions.clear();
  step.motions.clear();
}

std::optional<task::MotionRefusal> Cook::refusal_of(const task::PlanStep& action, const std::string& failure) const {
  const task::Motion* motion = library_->find_motion(action.motion);
  if (!motion) return std::nullopt;
  const auto role = [&](int variable) -> std::string {
    if (variable < 0) return "";
    const std::string& name = motion->variables[static_cast<size_t>(variable)].name;
    const std::string* value = action.argument(name.starts_with('?') ? name.substr(1) : name);
    return value ? *value : "";
  };
  task::MotionRefusal refusal{role(motion->manipulation.hand), motion->name, role(motion->manipulation.object),
                              role(motion->manipulation.location), failure};
  if (refusal.hand.empty() || refusal.object.empty()) return std::nullopt;
  return refusal;
}

Cook::Attempt Cook::try_plan(const std::vector<size_t>& steps, const std::vector<std::vector<task::TargetState>>& changes) {
  auto segment = std::make_unique<Segment>();
  segment->kitchen = kitchen_;
  segment->targets.recipe = report_.recipe;
  segment->targets.file = kitchen_file_;
  for (size_t i = 0; i < steps.size(); ++i) {
    task::TargetScene scene;
    scene.description = report_.steps[steps[i]].text;
    scene.targets = changes[i];
    segment->targets.scenes.push_back(std::move(scene));
  }
  // The batch index of the unit an action is for: its targets scene.
  const auto unit_of = [&](const task::PlanStep& action) {
    const size_t scene = action.scene >= 1 ? static_cast<size_t>(action.scene) - 1 : 0;
    return std::min(scene, steps.size() - 1);
  };
  Attempt no_motion{Attempt::Result::NoMotion, "", 0};
  std::optional<ActionMotion> every_action;  // what all the accepted plan's actions got
  for (int round = 0;; ++round) {
    const task::World world(*library_, segment->kitchen);
    const task::PlannerOutcome outcome = planner_->plan(world, segment->targets);
    if (!outcome.solved()) {
      if (round == 0) return Attempt{Attempt::Result::NoTaskPlan, outcome.failure, 0};
      return no_motion;  // the refusals leave no plan: the last motion failure stands
    }
    // Whatever planned it, nothing leaves a use case unchecked.
    const task::ValidationResult check = task::Validator(world).validate(outcome.plan);
    if (!check.ok())
      throw Error(ErrorKind::Failed, "the planner's plan does not hold: " + task::feedback_text(*check.failure),
                  Location{kitchen_file_});
    segment->plan = outcome.plan;
    segment->plan.recipe = report_.recipe;
    if (!chain_) break;
    progress_.update("motion-planning units " + std::to_string(steps.front() + 1) + "-" + std::to_string(steps.back() + 1) +
                     (round ? " (re-plan " + std::to_string(round) + ")" : ""));
    const auto motion_start = std::chrono::steady_clock::now();
    std::optional<motion::PlanMotions> motions;
    std::string error;
    try {
      motions = chain_->plan(segment->kitchen, segment->plan);
    } catch (const Error& failed) {
      error = failed.message();  // a thing without a pose: the kitchen's geometry, not the plan's
    }
    report_.motion_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - motion_start).count();
    if (!motions) {
      report_.notes.push_back("units " + std::to_string(steps.front() + 1) + "-" + std::to_string(steps.back() + 1) +
                              ": no motion planned: " + error);
      every_action = ActionMotion{true, false, error};
      break;
    }
    if (motions->solved()) {
      chain_->accept(*motions);
      every_action = ActionMotion{true, true, ""};
      break;
    }
    const motion::StepMotion& failed = motions->steps.back();
    const task::PlanStep& action = segment->plan.steps[static_cast<size_t>(failed.step)];
    no_motion = Attempt{Attempt::Result::NoMotion, failed.failure, unit_of(action)};
    const std::optional<task::MotionRefusal> refusal = refusal_of(action, failed.failure);
    if (round >= request_.motion_rounds || !refusal) return no_motion;
    report_.fed_back.push_back(failed.failure);
    ++report_.motion_rounds;
    segment->kitchen.refusals.push_back(*refusal);
  }

  const task::World world(*library_, segment->kitchen);
  const task::ValidationResult check = task::Validator(world).validate(segment->plan);
  segment->steps = steps;
  for (const task::PlanStep& action : segment->plan.steps) {
    CookStep& step = report_.steps[steps[unit_of(action)]];
    step.actions.push_back(action);
    step.motions.push_back(every_action.value_or(ActionMotion{}));
  }
  // The kitchen as the plan leaves it (kitchen_ and the segment's copy list the objects alike).
  const std::vector<task::AttributeSpec>& declared = library_->attributes();
  for (size_t i = 0; i < kitchen_.objects.size(); ++i) {
    task::EnvironmentObject& object = kitchen_.objects[i];
    const task::EnvironmentObject& before = segment->kitchen.objects[i];
    const std::optional<task::EntityId> id = world.find(object.name);
    if (!id || !world.is_object(*id)) continue;
    object.move_to(world.name(world.place(check.final_state, *id)));
    object.attributes.clear();
    for (size_t k = 0; k < declared.size(); ++k) {
      const std::string& value = world.value_name(k, world.value(check.final_state, *id, k));
      if (value != declared[k].values.front() || !task::Environment::attribute(before, declared[k].name).empty())
        object.attributes.emplace_back(declared[k].name, value);
    }
  }
  for (size_t step : steps) segment_of_[step] = static_cast<int>(segments_.size());
  segments_.push_back(std::move(segment));
  return Attempt{};
}

void Cook::hand_over_for_motion(size_t step, const std::vector<task::TargetState>& change, const std::string& failure) {
  make_human(report_.steps[step], "no motion: " + failure);
  report_.steps[step].for_lack_of_motion = true;
  apply_to(kitchen_, change);
}

void Cook::plan_batch(const std::vector<size_t>& steps, const std::vector<std::vector<task::TargetState>>& changes) {
  if (steps.empty()) return;
  progress_.update("planning units " + std::to_string(steps.front() + 1) + "-" + std::to_string(steps.back() + 1) +
                   " (" + planner_->name() + " planner)");
  const Attempt together = try_plan(steps, changes);
  if (together.result == Attempt::Result::Planned) return;
  if (together.result == Attempt::Result::NoMotion) {
    // The units before the one no round moved are planned anew; it is tried alone from where they
    // leave the kitchen (a batch's plan may have put its things where no arm moves them), and goes to
    // a human when that fails too; then the units after it.
    const auto at = static_cast<std::ptrdiff_t>(together.unit);
    plan_batch({steps.begin(), steps.begin() + at}, {changes.begin(), changes.begin() + at});
    const size_t unit = steps[together.unit];
    const Attempt alone = steps.size() > 1 ? try_plan({unit}, {changes[together.unit]}) : together;
    if (alone.result != Attempt::Result::Planned)
      hand_over_for_motion(unit, changes[together.unit],
                           alone.result == Attempt::Result::NoMotion ? alone.failure : together.failure);
    plan_batch({steps.begin() + at + 1, steps.end()}, {changes.begin() + at + 1, changes.end()});
    return;
  }
  // Together they fail: each alone, so that one unit the robot cannot reach does not take the others;
  // then with its exact contents as places, since the kitchen's one object per label may hold more
  // than the recipe's did (a pan poured with all it held).
  for (size_t i = 0; i < steps.size(); ++i) {
    Attempt alone = steps.size() > 1 ? try_plan({steps[i]}, {changes[i]}) : together;
    if (alone.result == Attempt::Result::NoTaskPlan)
      if (const auto places = contents_as_places(changes[i])) {
        const Attempt relaxed = try_plan({steps[i]}, {*places});
        if (relaxed.result != Attempt::Result::NoTaskPlan) alone = relaxed;
      }
    if (alone.result == Attempt::Result::Planned) continue;
    if (alone.result == Attempt::Result::NoMotion) {
      hand_over_for_motion(steps[i], changes[i], alone.failure);
      continue;
    }
    make_human(report_.steps[steps[i]], "the task planner found no robot plan: " + alone.failure);
    apply_to(kitchen_, changes[i]);
  }
}

std::string Cook::script_json() const {
  ordered_json script;
  script["recipe"] = report_.recipe;
  script["goal"] = object_text(dish_goal(request_.dish).node);
  script["kitchen"] = kitchen_file_;
  script["planner"] = planner_->name();
  script["units"] = report_.steps.size();
  script["robot_units"] = report_.robot_units;
  script["human_units"] = report_.human_units;
  script["motion_planned"] = report_.motion_planned;
  if (report_.motion_planned) {
    script["moved_actions"] = report_.moved_actions;
    script["no_motion_units"] = report_.no_motion_units;
    script["motion_rounds"] = report_.motion_rounds;
    script["fed_back"] = report_.fed_back;
  }
  script["steps"] = ordered_json::array();
  for (size_t i = 0; i < report_.steps.size(); ++i) {
    const CookStep& step = report_.steps[i];
    ordered_json entry;
    entry["unit"] = i + 1;
    entry["unit_id"] = step.unit_id;
    entry["motion"] = step.motion;
    entry["origin"] = step.origin;
    entry["by"] = step.by_robot ? "robot" : "human";
    entry["foon"] = step.text;
    if (step.by_robot) {
      entry["robot_motions"] = step.robot_motions;
      const task::Plan actions{report_.recipe, step.actions};
      entry["actions"] = ordered_json::parse(task::plan_to_json(actions, *library_))["steps"];
      for (size_t a = 0; a < step.motions.size() && a < entry["actions"].size(); ++a) {
        if (!step.motions[a].planned) continue;
        entry["actions"][a]["has_motion"] = step.motions[a].solved;
        if (!step.motions[a].solved) entry["actions"][a]["motion_failure"] = step.motions[a].failure;
      }
    } else {
      entry["reason"] = step.reason;
    }
    script["steps"].push_back(std::move(entry));
  }
  script["notes"] = report_.notes;
  return script.dump(2) + "\n";
}

std::string Cook::script_text() const {
  std::string text = "# " + report_.recipe + ": " + std::to_string(report_.steps.size()) + " units, " +
                     std::to_string(report_.robot_units) + " by the robot (" + std::to_string(report_.actions) +
                     " actions), " + std::to_string(report_.human_units) + " by a human\n";
  if (report_.motion_planned) text += "# " + motion_summary(report_) + "\n";
  for (size_t i = 0; i < report_.steps.size(); ++i) {
    const CookStep& step = report_.steps[i];
    text += std::to_string(i + 1) + ". " + step.motion + " (" + (step.by_robot ? "robot" : "human") + ", " + step.origin + ")\n";
    text += "   # " + step.text + "\n";
    if (step.by_robot) {
      const std::string actions = task::plan_to_text(task::Plan{report_.recipe, step.actions}, *library_);
      size_t action = 0;
      for (size_t start = 0; start < actions.size();) {
        size_t end = actions.find('\n', start);
        if (end == std::string::npos) end = actions.size();
        if (const std::string line = actions.substr(start, end - start); !line.empty() && line[0] != '#') {
          text += "   " + line;
          if (action < step.motions.size() && step.motions[action].planned)
            text += step.motions[action].solved ? "   [motion]" : "   [no motion: " + step.motions[action].failure + "]";
          text += "\n";
          ++action;
        }
        start = end + 1;
      }
    } else {
      text += "   human: " + step.reason + "\n";
    }
  }
  return text;
}

Recipe Cook::script_recipe() {
  const Universe& universe = view_->universe();
  Recipe recipe;
  const task::PlanProvenance provenance{kitchen_file_, planner_->name(), "", utc_now_iso8601()};
  for (size_t i = 0; i < report_.steps.size();) {
    if (segment_of_[i] >= 0) {
      const Segment& segment = *segments_[segment_of_[i]];
      const task::World world(*library_, segment.kitchen);
      Recipe robot = task::plan_to_recipe(world, segment.plan, &segment.targets, provenance);
      for (UnitOccurrence& occurrence : robot.units) recipe.units.push_back(std::move(occurrence));
      i += segment.steps.size();
      continue;
    }
    const UniverseUnit& unit = universe.units[report_.steps[i].unit];
    UnitOccurrence occurrence;
    for (const UnitEdge& edge : unit.inputs) occurrence.unit.inputs.push_back({universe.objects[edge.object], edge.in_motion, {}});
    occurrence.unit.motion = unit.motion;
    for (const UnitEdge& edge : unit.outputs) occurrence.unit.outputs.push_back({universe.objects[edge.object], edge.in_motion, {}});
    recipe.units.push_back(std::move(occurrence));
    ++i;
  }
  for (size_t i = 0; i < recipe.units.size(); ++i) recipe.units[i].span.position = static_cast<int>(i);

  // The stored plan (foonkb plans, plan --recipe, motion --recipe): the robot's actions in order,
  // and the targets when one segment holds them all.
  task::StoredPlan stored;
  stored.recipe = report_.recipe;
  stored.kitchen = task::kitchen_name(initial_kitchen_);
  stored.kitchen_file = kitchen_file_;
  stored.kitchen_hash = task::kitchen_hash(initial_kitchen_);
  stored.planner = planner_->name();
  stored.time = provenance.time;
  stored.steps = report_.actions;
  if (segments_.size() == 1) stored.targets = segments_.front()->targets.to_json();
  task::Plan actions{report_.recipe, {}};
  for (const CookStep& step : report_.steps) actions.steps.insert(actions.steps.end(), step.actions.begin(), step.actions.end());
  stored.plan = nlohmann::json::parse(task::plan_to_json(actions, *library_));
  ordered_json details;
  details["goal"] = object_text(dish_goal(request_.dish).node);
  task::write_stored_plan(details, stored);
  details["units"] = ordered_json::array();
  for (const CookStep& step : report_.steps) details["units"].push_back(step.unit_id);
  details["robot_units"] = report_.robot_units;
  details["human_units"] = report_.human_units;
  recipe.source.kind = "plan";
  recipe.source.name = report_.recipe;
  recipe.source.path = request_.out.string();
  recipe.source.content_hash = content_hash(report_.recipe + "\n" + stored.kitchen_hash + "\n" + script_text());
  recipe.source.details_json = details.dump();
  return recipe;
}

CookReport Cook::run() {
  planner_ = make_task_planner(request_.planner, request_.planner_settings);
  library_.emplace(task::MotionLibrary::load(request_.library.empty() ? task::default_motion_library_path() : request_.library));
  grounding_.emplace(task::GroundingMap::load(
      request_.grounding.empty() ? task::default_grounding_path() : request_.grounding, *library_));
  initial_kitchen_ = task::Environment::load(request_.environment, *library_);
  kitchen_ = initial_kitchen_;
  kitchen_file_ = request_.environment.string();
  report_.recipe = "cook " + normalize_label(request_.dish.goal) + " in " + (kitchen_.name.empty() ? kitchen_file_ : kitchen_.name);
  report_.files = PlanFiles::beside(request_.out);
  for (const std::string& form : kitchen_.inferred_forms()) report_.notes.push_back("form inferred: " + form);
  if (request_.motion && !has_geometry(kitchen_)) {
    report_.notes.push_back("the kitchen " + kitchen_file_ + " has no geometry: no motion planned");
  } else if (request_.motion) {
    robot_.emplace(motion::load_robot_model(request_.robot.empty() ? motion::default_robot_model_path() : request_.robot));
    chain_.emplace(*robot_, *library_, request_.motion_settings);
    report_.motion_planned = true;
  }

  // 1. The tree, from the recipes' starting items the kitchen has.
  view_.emplace(UniverseView::read(database_));
  const UniverseGraph& graph = view_->graph();
  const Universe& universe = view_->universe();
  std::set<std::string> kitchen_names;
  for (const task::EnvironmentObject& object : kitchen_.objects) kitchen_names.insert(grounding_->canonical_object(object.name));
  std::vector<ObjectNode> items;
  for (size_t object : foon_recipe_starts(universe, resolve_goal(graph, dish_goal(request_.dish))))
    if (kitchen_names.count(grounding_->canonical_object(universe.objects[object].label))) items.push_back(universe.objects[object]);
  const AvailableObjects kitchen(graph, items);
  progress_.update("retrieving the task tree");
  try {
    report_.tree = retrieve_dish_tree(graph, kitchen, request_.dish);
  } catch (const Error& error) {
    if (error.kind() != ErrorKind::NotFound || error.message().starts_with("the universe has")) throw;
    throw Error(ErrorKind::NotFound, "in the kitchen " + kitchen_file_ + ": " + error.message(), error.where());
  }
  progress_.done("task tree: " + std::to_string(report_.tree.units.size()) + " units, " +
                 std::to_string(report_.tree.from_kitchen.size()) + " object nodes from the kitchen");

  // 2. Grounding, every unit before any planning.
  for (size_t unit : report_.tree.units) {
    CookStep step;
    step.unit = unit;
    step.unit_id = universe.units[unit].id;
    step.motion = universe.units[unit].motion;
    step.text = side_text(universe, universe.units[unit].inputs) + " -" + step.motion + "-> " +
                side_text(universe, universe.units[unit].outputs);
    step.origin = origin_of(unit).text();
    ground_unit(step);
    report_.steps.push_back(std::move(step));
  }
  segment_of_.assign(report_.steps.size(), -1);

  // 3-4. Robot batches between human steps; a human step's change applied as if done.
  std::vector<size_t> batch;
  std::vector<std::vector<task::TargetState>> changes;
  projected_ = kitchen_;
  for (size_t i = 0; i < report_.steps.size(); ++i) {
    CookStep& step = report_.steps[i];
    std::vector<std::string> notes;
    note_products(step.unit);
    std::vector<task::TargetState> change = change_of(step.unit, notes);
    for (const std::string& note : notes) report_.notes.push_back("unit " + std::to_string(i + 1) + ": " + note);
    if (step.by_robot && change.empty())
      make_human(step, "its change is not part of the robot's state (" +
                           (notes.empty() ? std::string("nothing the kitchen shows changes") : notes.front()) + ")");
    if (step.by_robot) {
      apply_to(projected_, change);
      batch.push_back(i);
      changes.push_back(std::move(change));
      continue;
    }
    plan_batch(batch, changes);
    batch.clear();
    changes.clear();
    apply_to(kitchen_, change);
    projected_ = kitchen_;
  }
  plan_batch(batch, changes);
  for (const auto& segment : segments_) report_.segments.push_back(RobotSegment{segment->kitchen, segment->plan});
  for (const CookStep& step : report_.steps) {
    (step.by_robot ? report_.robot_units : report_.human_units) += 1;
    report_.actions += step.actions.size();
    report_.no_motion_units += step.for_lack_of_motion ? 1 : 0;
    for (const ActionMotion& motion : step.motions) report_.moved_actions += motion.solved ? 1 : 0;
  }
  progress_.done("grounded: " + std::to_string(report_.robot_units) + " units by the robot (" +
                 std::to_string(report_.actions) + " actions, every plan validated), " +
                 std::to_string(report_.human_units) + " by a human");
  if (report_.motion_planned) progress_.done(motion_summary(report_));

  // 5. The files under temporary names, the merge committed, then the files renamed: a failed write
  // leaves the database as it was.
  const Recipe recipe = script_recipe();
  StagedFiles staged;
  staged.write(report_.files.json, script_json());
  staged.write(report_.files.text, script_text());
  if (request_.merge) {
    reader_.reset();
    Store store = Store::open(database_);
    store.transaction([&] { report_.merged = store.merge(recipe); });
  }
  staged.commit();
  return std::move(report_);
}

}  // namespace

std::string motion_summary(const CookReport& report) {
  return "motion: " + std::to_string(report.moved_actions) + " of " + std::to_string(report.actions) +
         " actions moved; re-planning rounds: " + std::to_string(report.motion_rounds) +
         "; units handed to a human for lack of a motion: " + std::to_string(report.no_motion_units);
}

CookReport cook(const CookRequest& request, const std::filesystem::path& database, Progress& progress) {
  return Cook(request, database, progress).run();
}

}  // namespace foonkb::pipeline
