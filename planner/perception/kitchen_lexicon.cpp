#include "planner/perception/kitchen_lexicon.h"

#include <algorithm>
#include <map>
#include <set>

#include "src/model/text.h"

namespace foonkb::perception {

namespace {

// Synonyms compare in their comparable form, so that "Frying Pan" and "frying pan" are one word.
std::string key(const std::string& word) { return to_utf8(comparable(word)); }

std::string head_noun(const std::string& name) {
  const size_t space = name.rfind(' ');
  return space == std::string::npos ? std::string() : name.substr(space + 1);
}

void add_unique(std::vector<std::string>& words, const std::string& word) {
  if (std::none_of(words.begin(), words.end(), [&](const std::string& w) { return key(w) == key(word); }))
    words.push_back(word);
}

}  // namespace

Lexicon kitchen_lexicon(const Lexicon& words, const task::GroundingMap& grounding, const task::Environment& environment) {
  std::set<std::string> object_words;
  for (const LexiconEntry& entry : words.object_entries())
    for (const std::string& synonym : entry.synonyms) object_words.insert(key(synonym));

  std::vector<LexiconEntry> actions = words.action_entries();
  for (const auto& [label, motion] : grounding.motion_entries()) {
    if (motion.robot_motions.size() != 1 || object_words.count(key(label))) continue;
    for (LexiconEntry& action : actions)
      if (action.name == motion.robot_motions[0]) add_unique(action.synonyms, label);
  }

  // How many kitchen objects each head noun and name is: a head noun shared is no one's.
  std::map<std::string, int> uses;
  for (const task::EnvironmentObject& object : environment.objects) {
    ++uses[key(object.name)];
    if (const std::string head = head_noun(object.name); !head.empty()) ++uses[key(head)];
  }
  std::vector<LexiconEntry> objects;
  std::set<std::string> claimed;
  for (const task::EnvironmentObject& object : environment.objects) {
    LexiconEntry entry{object.name, "", "", {}};
    std::vector<std::string> names = {object.name};
    if (const std::string head = head_noun(object.name); !head.empty() && uses[key(head)] == 1) names.push_back(head);
    for (const std::string& name : names) {
      add_unique(entry.synonyms, name);
      if (const LexiconEntry* general = words.find_object(name)) {
        for (const std::string& synonym : general->synonyms) add_unique(entry.synonyms, synonym);
        if (entry.kind.empty()) entry.kind = general->kind;
      }
      for (const std::string& synonym : grounding.object_synonyms(name)) add_unique(entry.synonyms, synonym);
    }
    for (const std::string& synonym : entry.synonyms) claimed.insert(key(synonym));
    objects.push_back(std::move(entry));
  }
  for (const LexiconEntry& general : words.object_entries()) {
    if (environment.find_object(general.name)) continue;
    LexiconEntry entry{general.name, general.status, general.kind, {}};
    for (const std::string& synonym : general.synonyms)
      if (!claimed.count(key(synonym))) entry.synonyms.push_back(synonym);
    if (!entry.synonyms.empty()) objects.push_back(std::move(entry));
  }
  return Lexicon(std::move(actions), std::move(objects));
}

std::vector<const task::EnvironmentObject*> kitchen_objects_for(const std::string& name, const Lexicon& lexicon,
                                                               const task::Environment& environment) {
  if (const task::EnvironmentObject* object = environment.find_object(name)) return {object};
  const LexiconEntry* entry = lexicon.find_object(name);
  if (entry && !entry->kind.empty())
    if (const task::EnvironmentObject* object = environment.find_object(entry->kind)) return {object};
  std::vector<const task::EnvironmentObject*> found;
  for (const LexiconEntry& other : lexicon.object_entries())
    if (other.kind == name)
      if (const task::EnvironmentObject* object = environment.find_object(other.name)) found.push_back(object);
  return found;
}

}  // namespace foonkb::perception
