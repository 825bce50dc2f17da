#include "planner/perception/lexicon_targets.h"

#include <algorithm>
#include <map>
#include <set>

#include "planner/perception/kitchen_lexicon.h"
#include "src/model/text.h"

namespace foonkb::perception {

namespace {

enum class Role { Patient, Destination };

struct Mention {
  const task::EnvironmentObject* object;
  Role role;
};

bool starts_with(const std::u32string& text, size_t at, std::u32string_view prefix) {
  return text.compare(at, prefix.size(), prefix) == 0;
}

// The role of each mentioned object, from the particle after it (Japanese) or the preposition
// before it (English). A conjunct ("牛肉と玉ねぎを") takes the role of the next mention.
std::vector<Role> roles(const std::u32string& text, const std::vector<TermMatch>& matches) {
  std::vector<Role> result(matches.size(), Role::Patient);
  std::vector<bool> conjunct(matches.size(), false);
  for (size_t i = 0; i < matches.size(); ++i) {
    size_t after = matches[i].position + comparable(matches[i].synonym).size();
    while (after < text.size() && text[after] == U' ') ++after;
    if (is_cjk(text[matches[i].position])) {
      // "上に"/"中に" too: OCR sometimes loses the small "の".
      if (starts_with(text, after, U"の上") || starts_with(text, after, U"の中") || starts_with(text, after, U"上に") ||
          starts_with(text, after, U"中に") || starts_with(text, after, U"に") ||
          starts_with(text, after, U"へ") || starts_with(text, after, U"で"))
        result[i] = Role::Destination;
      else if (starts_with(text, after, U"と") || after >= text.size() || !is_cjk(text[after]))
        conjunct[i] = !starts_with(text, after, U"を");
      continue;
    }
    // English: the word before the mention, skipping articles.
    std::vector<std::u32string> words;
    std::u32string word;
    for (size_t at = 0; at < matches[i].position; ++at) {
      if (text[at] == U' ') {
        if (!word.empty()) words.push_back(word);
        word.clear();
      } else {
        word.push_back(text[at]);
      }
    }
    if (!word.empty()) words.push_back(word);
    while (!words.empty() && (words.back() == U"the" || words.back() == U"a" || words.back() == U"an" ||
                              words.back() == U"some" || words.back() == U"top" || words.back() == U"of"))
      words.pop_back();
    static const std::set<std::u32string> prepositions = {U"in", U"into", U"on", U"onto", U"over", U"to", U"inside"};
    if (!words.empty() && prepositions.count(words.back())) result[i] = Role::Destination;
  }
  for (size_t i = matches.size(); i-- > 0;)
    if (conjunct[i] && i + 1 < matches.size()) result[i] = result[i + 1];
  return result;
}

// The kitchen as the scenes so far left it: where things are, their status, the cooking vessel.
struct Kitchen {
  std::map<std::string, std::string> place, status;
  std::string vessel;  // the container the cooking happens in, once one is known

  std::vector<std::string> contents(const std::string& container) const {
    std::vector<std::string> inside;
    for (const auto& [name, where] : place)
      if (where == container) inside.push_back(name);
    return inside;
  }
};

class SceneGrounding {
 public:
  SceneGrounding(const Lexicon& lexicon, const task::Environment& environment, Kitchen& kitchen,
                 std::vector<std::string>& notes, int scene)
      : lexicon_(lexicon), environment_(environment), kitchen_(kitchen), notes_(notes), scene_(scene) {}

  std::vector<task::TargetState> ground(const SceneInput& scene) {
    const std::u32string text = comparable(scene.subtitle);
    const std::vector<Role> object_roles = roles(text, scene.objects);
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      const auto objects = kitchen_objects_for(scene.objects[i].name, lexicon_, environment_);
      if (objects.empty())
        note("'" + scene.objects[i].synonym + "' (" + scene.objects[i].name + ") is not in the kitchen " + environment_.name);
      for (const task::EnvironmentObject* object : objects)
        if (std::none_of(mentions_.begin(), mentions_.end(), [&](const Mention& m) { return m.object == object; }))
          mentions_.push_back({object, object_roles[i]});
    }
    for (const TermMatch& action : scene.actions) apply(action.name);
    std::vector<task::TargetState> targets;
    for (const std::string& name : touched_) {
      task::TargetState target{name, {}, {}};
      if (moved_.count(name)) target.attributes.emplace_back("place", kitchen_.place[name]);
      if (status_changed_.count(name)) target.attributes.emplace_back("status", kitchen_.status[name]);
      if (served_.count(name)) {
        std::vector<std::string> inside = kitchen_.contents(name);
        std::sort(inside.begin(), inside.end());
        target.contents = inside;
      }
      if (!target.attributes.empty() || target.contents) targets.push_back(std::move(target));
    }
    return targets;
  }

 private:
  void note(const std::string& text) { notes_.push_back("scene " + std::to_string(scene_) + ": " + text); }
  void touch(const std::string& name) {
    if (std::find(touched_.begin(), touched_.end(), name) == touched_.end()) touched_.push_back(name);
  }
  void set_place(const std::string& name, const std::string& where) {
    kitchen_.place[name] = where;
    moved_.insert(name);
    touch(name);
  }
  void set_status(const std::string& name, const std::string& value) {
    kitchen_.status[name] = value;
    status_changed_.insert(name);
    touch(name);
  }
  std::vector<const task::EnvironmentObject*> with_role(Role role) const {
    std::vector<const task::EnvironmentObject*> found;
    for (const Mention& mention : mentions_)
      if (mention.role == role) found.push_back(mention.object);
    return found;
  }
  // The container named as destination or place; an ingredient named there stands for the
  // container that holds it ("ご飯の上に" -> the rice bowl).
  std::string destination() const {
    for (const task::EnvironmentObject* object : with_role(Role::Destination)) {
      if (object->kind == task::EntityKind::Ingredient) {
        const auto where = kitchen_.place.find(object->name);
        const task::EnvironmentObject* holder = where == kitchen_.place.end() ? nullptr : environment_.find_object(where->second);
        if (holder && holder->kind == task::EntityKind::Container) return holder->name;
        continue;
      }
      if (object->kind == task::EntityKind::Container || object->kind == task::EntityKind::Machine) return object->name;
    }
    return "";
  }

  // Where mixing or cooking happens: the destination, else a container named as what is worked
  // on ("heat the pot"; "fry the garlic ina skillet", where OCR lost the preposition's space).
  std::string working_container() const {
    if (std::string where = destination(); !where.empty()) return where;
    for (const task::EnvironmentObject* object : with_role(Role::Patient))
      if (object->kind == task::EntityKind::Container) return object->name;
    return "";
  }

  void apply(const std::string& action) {
    const std::vector<const task::EnvironmentObject*> patients = with_role(Role::Patient);
    const auto ingredients = [&] {
      std::vector<std::string> names;
      for (const auto* object : patients)
        if (object->kind == task::EntityKind::Ingredient) names.push_back(object->name);
      return names;
    };
    const LexiconEntry* entry = lexicon_.find_action(action);
    const std::string status = entry ? entry->status : "";
    if (action == "Cut") {
      for (const std::string& name : ingredients()) set_status(name, status);
      if (ingredients().empty()) note("Cut names no ingredient");
    } else if (action == "Mix") {
      // "Dissolve the miso in the soup": no kitchen object named as the place is the cooking vessel.
      const std::string where = working_container().empty() ? kitchen_.vessel : working_container();
      for (const std::string& name : ingredients()) {
        if (!where.empty()) set_place(name, where);
        set_status(name, status);
      }
      if (ingredients().empty()) note("Mix names no ingredient");
    } else if (action == "Pour" || action == "Place") {
      place_into(patients);
    } else if (action == "Cook") {
      const std::string where = working_container();
      if (!where.empty() && environment_.find_object(where)->kind == task::EntityKind::Container) kitchen_.vessel = where;
      for (const std::string& name : ingredients()) {
        if (!kitchen_.vessel.empty() && kitchen_.place[name] != kitchen_.vessel) set_place(name, kitchen_.vessel);
        set_status(name, status);
      }
      if (!kitchen_.vessel.empty())
        for (const std::string& name : kitchen_.contents(kitchen_.vessel)) set_status(name, status);
    }
  }

  void place_into(const std::vector<const task::EnvironmentObject*>& patients) {
    std::string where = destination();
    std::vector<const task::EnvironmentObject*> moved;
    for (const auto* object : patients)
      if (object->name != where && object->kind != task::EntityKind::Machine) moved.push_back(object);
    if (where.empty()) where = kitchen_.vessel;
    if (where.empty()) {
      note("the subtitle names no destination and no cooking vessel is known yet");
      return;
    }
    const task::EnvironmentObject* target = environment_.find_object(where);
    if (moved.empty()) {
      // Serving: what the vessel holds goes to the destination.
      if (kitchen_.vessel.empty() || kitchen_.vessel == where) {
        note("nothing to move to " + where);
        return;
      }
      // One target says it: the destination's contents (which imply each one's place).
      for (const std::string& name : kitchen_.contents(kitchen_.vessel)) kitchen_.place[name] = where;
      served_.insert(where);
      touch(where);
      return;
    }
    for (const auto* object : moved) {
      set_place(object->name, where);
      if (target->kind == task::EntityKind::Machine && object->kind == task::EntityKind::Container) kitchen_.vessel = object->name;
    }
  }

  const Lexicon& lexicon_;
  const task::Environment& environment_;
  Kitchen& kitchen_;
  std::vector<std::string>& notes_;
  int scene_;
  std::vector<Mention> mentions_;
  std::vector<std::string> touched_;
  std::set<std::string> moved_, status_changed_, served_;
};

}  // namespace

LexiconTargetEstimator::LexiconTargetEstimator(const Lexicon& lexicon, const task::Environment& environment)
    : lexicon_(lexicon), environment_(environment) {}

EstimatedTargets LexiconTargetEstimator::estimate(const VideoInput& scenes, const std::string& recipe) const {
  EstimatedTargets result;
  result.targets.recipe = recipe;
  result.targets.video = scenes.video;
  Kitchen kitchen;
  for (const task::EnvironmentObject& object : environment_.objects) {
    kitchen.place[object.name] = object.place;
    kitchen.status[object.name] = task::Environment::attribute(object, "status");
  }
  for (const SceneInput& scene : scenes.scenes) {
    task::TargetScene target_scene{scene.subtitle, scene.reason, scene.start, scene.end, scene.relevant, {}};
    if (scene.relevant && !scene.subtitle.empty()) {
      SceneGrounding grounding(lexicon_, environment_, kitchen, result.notes, scene.index);
      target_scene.targets = grounding.ground(scene);
      if (target_scene.targets.empty()) result.notes.push_back("scene " + std::to_string(scene.index) + ": no target could be grounded in '" + scene.subtitle + "'");
    } else if (scene.relevant) {
      result.notes.push_back("scene " + std::to_string(scene.index) +
                             ": cooking without subtitle; the offline estimator cannot tell what happens (an LLM sees the grid)");
    }
    result.targets.scenes.push_back(std::move(target_scene));
  }
  return result;
}

}  // namespace foonkb::perception
