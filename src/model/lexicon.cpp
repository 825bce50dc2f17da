#include "src/model/lexicon.h"

#include <algorithm>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <optional>

#include "src/model/text.h"
#include "src/model/error.h"
#include "src/model/input_file.h"

namespace foonkb {

namespace {

std::vector<LexiconEntry> read_entries(const nlohmann::json& document, const std::string& key, const std::string& file) {
  if (!document.contains(key) || !document[key].is_array())
    throw Error(ErrorKind::BadInput, "expected an array", {file, 0, "/" + key});
  std::vector<LexiconEntry> entries;
  for (size_t i = 0; i < document[key].size(); ++i) {
    const nlohmann::json& item = document[key][i];
    const std::string path = "/" + key + "/" + std::to_string(i);
    if (!item.is_object() || !item.contains("name") || !item["name"].is_string())
      throw Error(ErrorKind::BadInput, "an entry needs a string \"name\"", {file, 0, path});
    LexiconEntry entry{item["name"].get<std::string>(), item.value("status", std::string()),
                       item.value("prepared", std::string())};
    for (const std::string language : {"eng", "jpn"}) {
      if (!item.contains(language)) continue;
      if (!item[language].is_array())
        throw Error(ErrorKind::BadInput, "expected an array of words", {file, 0, path + "/" + language});
      for (size_t j = 0; j < item[language].size(); ++j) {
        const auto& word = item[language][j];
        if (!word.is_string() || comparable(word.get<std::string>()).empty())
          throw Error(ErrorKind::BadInput, "expected a non-empty word",
                      {file, 0, path + "/" + language + "/" + std::to_string(j)});
        entry.synonyms.push_back(word.get<std::string>());
      }
    }
    entry.synonyms.push_back(entry.name);
    entries.push_back(std::move(entry));
  }
  return entries;
}

// How close a synonym must come: short words exactly, longer ones within one edit per six
// letters (or per three CJK characters, which carry more information each). An approximate match
// must begin with the synonym's first character, which keeps "作ります" from being "切ります".
double required_score(const std::u32string& synonym) {
  const bool cjk = std::any_of(synonym.begin(), synonym.end(), is_cjk);
  if (cjk) return synonym.size() >= 3 ? 0.66 : 1.0;
  return synonym.size() >= 6 ? 0.8 : 1.0;
}

bool word_start(const std::u32string& text, size_t at) {
  return at == 0 || text[at - 1] == U' ' || is_cjk(text[at - 1]) || is_cjk(text[at]);
}

// Best match of `synonym` in `text`: exact occurrences at a word start first, else approximate.
bool find_synonym(const std::u32string& synonym, const std::u32string& text, size_t& position, double& score) {
  for (size_t at = text.find(synonym); at != std::u32string::npos; at = text.find(synonym, at + 1)) {
    if (word_start(text, at)) {
      position = at, score = 1.0;
      return true;
    }
  }
  const double needed = required_score(synonym);
  if (needed >= 1.0) return false;
  // Slide a window a little longer than the synonym and keep the best-scoring place.
  double best = 0;
  size_t best_at = 0;
  const size_t window = synonym.size() + 1;
  for (size_t at = 0; at < text.size(); ++at) {
    if (!word_start(text, at) || text[at] != synonym[0]) continue;
    const double value = substring_similarity(synonym, std::u32string_view(text).substr(at, window));
    if (value > best) best = value, best_at = at;
  }
  if (best < needed) return false;
  position = best_at, score = best;
  return true;
}

std::vector<TermMatch> match(const std::vector<LexiconEntry>& entries, std::string_view text) {
  const std::u32string form = comparable(text);
  struct Candidate {
    TermMatch match;
    size_t length;
  };
  std::vector<Candidate> found;
  for (const LexiconEntry& entry : entries) {
    std::optional<Candidate> best;
    for (const std::string& synonym : entry.synonyms) {
      const std::u32string pattern = comparable(synonym);
      size_t position = 0;
      double score = 0;
      if (!find_synonym(pattern, form, position, score)) continue;
      const Candidate candidate{{entry.name, synonym, position, score}, pattern.size()};
      if (!best || score > best->match.score || (score == best->match.score && candidate.length > best->length))
        best = candidate;
    }
    if (best) found.push_back(*best);
  }
  // Longer matches hide shorter ones they contain.
  std::vector<TermMatch> result;
  for (const Candidate& candidate : found) {
    const bool hidden = std::any_of(found.begin(), found.end(), [&](const Candidate& other) {
      return other.length > candidate.length && other.match.position <= candidate.match.position &&
             candidate.match.position + candidate.length <= other.match.position + other.length;
    });
    if (!hidden) result.push_back(candidate.match);
  }
  std::stable_sort(result.begin(), result.end(),
                   [](const TermMatch& a, const TermMatch& b) { return a.position < b.position; });
  return result;
}

}  // namespace

Lexicon Lexicon::load(const std::filesystem::path& file) {
  const std::string name = file.string();
  const nlohmann::json document = read_json_file(file, "lexicon");
  Lexicon lexicon;
  lexicon.actions_ = read_entries(document, "actions", name);
  lexicon.objects_ = read_entries(document, "objects", name);
  return lexicon;
}

std::vector<TermMatch> Lexicon::actions(std::string_view text) const { return match(actions_, text); }
std::vector<TermMatch> Lexicon::objects(std::string_view text) const { return match(objects_, text); }

std::filesystem::path default_lexicon_path() {
  if (const char* path = std::getenv("FOONKB_LEXICON"); path && *path) return path;
  if (const char* data = std::getenv("FOONKB_DATA_DIR"); data && *data) return std::filesystem::path(data) / "lexicon.json";
  return std::filesystem::path(FOONKB_DATA_DIR_DEFAULT) / "lexicon.json";
}

void to_json(nlohmann::json& json, const TermMatch& match) {
  json = {{"name", match.name}, {"synonym", match.synonym}, {"position", match.position}, {"score", match.score}};
}

void from_json(const nlohmann::json& json, TermMatch& match) {
  match = {json.at("name").get<std::string>(), json.at("synonym").get<std::string>(),
           json.at("position").get<size_t>(), json.at("score").get<double>()};
}

const LexiconEntry* Lexicon::find_action(std::string_view name) const {
  for (const LexiconEntry& entry : actions_)
    if (entry.name == name) return &entry;
  return nullptr;
}

}  // namespace foonkb
