#include "planner/task/grounding.h"

#include <cstdlib>

#include "planner/task/json_input.h"
#include "planner/task/physical_form.h"
#include "src/model/identity.h"

namespace foonkb::task {
namespace {

using nlohmann::json;

std::string first_word(const std::string& label) { return label.substr(0, label.find(' ')); }

std::string last_word(const std::string& label) {
  const size_t space = label.rfind(' ');
  return space == std::string::npos ? label : label.substr(space + 1);
}

// "off (ready)" -> "off".
std::string without_parenthesis(const std::string& label) {
  const size_t open = label.find(" (");
  return open == std::string::npos ? label : label.substr(0, open);
}

std::vector<std::string> split_and(const std::string& label) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (size_t at; (at = label.find(" and ", start)) != std::string::npos; start = at + 5)
    parts.push_back(label.substr(start, at - start));
  parts.push_back(label.substr(start));
  return parts;
}

// Remembers where each key was first given, so that a second one is refused naming the first.
class FirstSeen {
 public:
  FirstSeen(const std::string& file, std::string what) : file_(file), what_(std::move(what)) {}
  void add(const std::string& key, const std::string& path) {
    if (auto [at, inserted] = paths_.emplace(key, path); !inserted)
      fail(file_, path, "'" + key + "' " + what_ + " at " + at->second);
  }

 private:
  const std::string& file_;
  std::string what_;
  std::map<std::string, std::string> paths_;
};

}  // namespace

GroundingMap GroundingMap::load(const std::filesystem::path& file, const MotionLibrary& library) {
  const std::string name = file.string();
  return parse(read_json_file(file, "grounding map"), name, library);
}

GroundingMap GroundingMap::parse(const json& document, const std::string& file, const MotionLibrary& library) {
  check_schema(document, schemas::grounding, file);
  GroundingMap map;
  map.file_ = file;

  std::map<std::string, std::string, std::less<>> planned;  // normalised name -> description
  FirstSeen planned_names(file, "is planned already");
  const json& planned_motions = document.value("planned_motions", json::array());
  for (size_t i = 0; i < planned_motions.size(); ++i) {
    const std::string name = planned_motions[i]["name"].get<std::string>();
    planned_names.add(normalize_label(name), json_path(json_path("/planned_motions", i), "name"));
    planned.emplace(normalize_label(name), planned_motions[i]["description"].get<std::string>());
  }

  FirstSeen motion_labels(file, "has a motion grounding already");
  const json& motions = document["motions"];
  for (size_t i = 0; i < motions.size(); ++i) {
    const std::string base = json_path("/motions", i);
    const json& entry = motions[i];
    MotionGrounding grounding;
    grounding.entry_path = base;
    if (entry.contains("human")) {
      grounding.human_reason = entry["human"].get<std::string>();
    } else {
      const json& robot = entry["robot"];
      const json names = robot.is_array() ? robot : json::array({robot});
      for (size_t n = 0; n < names.size(); ++n) {
        const std::string name = names[n].get<std::string>();
        const std::string path = robot.is_array() ? json_path(json_path(base, "robot"), n) : json_path(base, "robot");
        if (const Motion* motion = library.find_motion(name)) {
          grounding.robot_motions.push_back(motion->name);
        } else if (auto found = planned.find(normalize_label(name)); found != planned.end()) {
          // A planned motion the library lacks: the step is the human's until the library has it.
          grounding.robot_motions.clear();
          grounding.planned_motion = name;
          grounding.human_reason = "the motion library " + library.file() + " has no " + name + " motion (to " +
                                   found->second + ")";
          break;
        } else {
          fail(file, path, "unknown robot motion '" + name + "': the motion library " + library.file() +
                               " has no such motion and planned_motions does not name it");
        }
      }
    }
    const json& labels = entry["labels"];
    for (size_t l = 0; l < labels.size(); ++l) {
      const std::string label = normalize_label(labels[l].get<std::string>());
      motion_labels.add(label, json_path(json_path(base, "labels"), l));
      map.motions_.emplace(label, grounding);
    }
  }

  for (const json& prefix : document.value("state_prefixes", json::array()))
    map.state_prefixes_.push_back(normalize_label(prefix.get<std::string>()));

  const json& states = document["states"];
  for (size_t i = 0; i < states.size(); ++i) {
    const std::string base = json_path("/states", i);
    const json& entry = states[i];
    StateEntry state{entry.value("attribute", ""), entry.value("value", ""), entry.value("ignored", ""), base,
                     entry.contains("value_from")};
    if (state.attribute == "form" && !parse_form(state.value))
      fail(file, json_path(base, "value"), "'" + state.value + "' is not a physical form (solid, liquid, powder, granular, paste)");
    const std::string when = entry.value("when", "");
    const Shape shape = when == "related" ? Related : when == "ingredients" ? Ingredients : when == "bare" ? Bare : AnyShape;
    const json& labels = entry["labels"];
    for (size_t l = 0; l < labels.size(); ++l) {
      const std::string label = normalize_label(labels[l].get<std::string>());
      const std::string path = json_path(json_path(base, "labels"), l);
      auto& slots = map.states_[label];
      // An entry for any shape and one for a given shape would both decide that shape.
      for (int other = 0; other < kShapes; ++other)
        if (slots[other] && (other == shape || other == AnyShape || shape == AnyShape))
          fail(file, path, "'" + label + "' has a state grounding for this shape already at " + slots[other]->path);
      slots[shape] = state;
    }
  }

  FirstSeen object_labels(file, "is in a synonym group already");
  const json& objects = document["objects"];
  for (size_t i = 0; i < objects.size(); ++i) {
    const std::string base = json_path("/objects", i);
    const std::string label = normalize_label(objects[i]["label"].get<std::string>());
    object_labels.add(label, json_path(base, "label"));
    map.canonical_objects_.emplace(label, label);
    const json& synonyms = objects[i]["synonyms"];
    for (size_t s = 0; s < synonyms.size(); ++s) {
      const std::string synonym = normalize_label(synonyms[s].get<std::string>());
      object_labels.add(synonym, json_path(json_path(base, "synonyms"), s));
      map.canonical_objects_.emplace(synonym, label);
    }
  }
  return map;
}

std::optional<MotionGrounding> GroundingMap::ground_motion(std::string_view label) const {
  return resolve_motion(normalize_label(label));
}

std::optional<MotionGrounding> GroundingMap::resolve_motion(const std::string& label) const {
  if (auto found = motions_.find(label); found != motions_.end()) return found->second;
  auto by_rule = [](std::optional<MotionGrounding> grounding) {
    if (grounding) grounding->decision = Decision::Rule;
    return grounding;
  };
  if (label.ends_with('*')) return by_rule(resolve_motion(normalize_label(label.substr(0, label.size() - 1))));
  if (const std::vector<std::string> parts = split_and(label); parts.size() > 1) {
    std::optional<MotionGrounding> whole;
    for (const std::string& part : parts) {
      std::optional<MotionGrounding> grounding = resolve_motion(part);
      if (!grounding) return std::nullopt;
      if (!whole) {
        whole = grounding;
        whole->robot_motions.clear();
      }
      if (!grounding->by_robot()) {
        whole->robot_motions.clear();
        whole->human_reason = part + ": " + grounding->human_reason;
        whole->planned_motion = grounding->planned_motion;
        return by_rule(whole);
      }
      for (const std::string& motion : grounding->robot_motions)
        if (whole->robot_motions.empty() || whole->robot_motions.back() != motion) whole->robot_motions.push_back(motion);
    }
    return by_rule(whole);
  }
  if (const std::string head = first_word(label); head != label) return by_rule(resolve_motion(head));
  return std::nullopt;
}

const GroundingMap::StateEntry* GroundingMap::find_state(const std::string& label, Shape shape) const {
  auto found = states_.find(label);
  if (found == states_.end()) return nullptr;
  if (found->second[shape]) return &*found->second[shape];
  if (found->second[AnyShape]) return &*found->second[AnyShape];
  return nullptr;
}

std::optional<StateGrounding> GroundingMap::ground_state(const State& state) const {
  const Shape shape = !state.related.empty() ? Related : !state.ingredients.empty() ? Ingredients : Bare;
  const std::string label = normalize_label(state.label);

  // The label itself, then what the rules reduce it to, in order.
  std::vector<std::string> candidates{label, without_parenthesis(label)};
  for (const std::string& prefix : state_prefixes_) {
    const std::string& bare = candidates[1];
    if (bare.size() > prefix.size() + 1 && bare.starts_with(prefix) &&
        (bare[prefix.size()] == ' ' || bare[prefix.size()] == '-'))
      candidates.push_back(bare.substr(prefix.size() + 1));
  }
  candidates.push_back(first_word(candidates[1]));
  candidates.push_back(last_word(candidates[1]));

  for (size_t i = 0; i < candidates.size(); ++i) {
    const StateEntry* entry = find_state(candidates[i], shape);
    if (!entry) continue;
    StateGrounding grounding;
    grounding.decision = i == 0 ? Decision::Entry : Decision::Rule;
    grounding.entry_path = entry->path;
    grounding.attribute = entry->attribute;
    grounding.ignored_reason = entry->ignored_reason;
    if (entry->value_from_objects) {
      if (!state.related.empty()) {
        grounding.values.push_back(canonical_object(state.related));
      } else {
        for (const std::string& ingredient : state.ingredients) grounding.values.push_back(canonical_object(ingredient));
      }
      if (grounding.values.empty() && grounding.attribute == "contents") grounding.values.push_back("empty");
    } else if (!entry->value.empty()) {
      grounding.values.push_back(entry->value);
    }
    return grounding;
  }
  return std::nullopt;
}

std::string GroundingMap::canonical_object(std::string_view label) const {
  const std::string normalized = normalize_label(label);
  for (const std::string& candidate : {normalized, with_singular_head(normalized)})
    if (auto found = canonical_objects_.find(candidate); found != canonical_objects_.end()) return found->second;
  return normalized;
}

std::vector<std::string> GroundingMap::object_synonyms(std::string_view label) const {
  const std::string group = canonical_object(label);
  std::vector<std::string> synonyms;
  for (const auto& [synonym, canonical] : canonical_objects_)
    if (canonical == group) synonyms.push_back(synonym);
  if (synonyms.empty()) synonyms.push_back(group);
  return synonyms;
}

std::filesystem::path default_grounding_path() {
  if (const char* path = std::getenv("FOONKB_GROUNDING"); path && *path) return path;
  return default_data_file("grounding.json");
}

}  // namespace foonkb::task
