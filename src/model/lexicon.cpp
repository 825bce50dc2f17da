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
    refuse_unknown_keys(item, {"name", "status", "kind", "eng", "jpn"}, file, path);
    for (const char* optional : {"status", "kind"})
      if (item.contains(optional) && !item[optional].is_string())
        throw Error(ErrorKind::BadInput, "expected a string", {file, 0, path + "/" + optional});
    LexiconEntry entry{item["name"].get<std::string>(), item.value("status", std::string()),
                       item.value("kind", std::string()), {}};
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

bool one_of(char32_t c, std::u32string_view set) { return set.find(c) != std::u32string_view::npos; }

// A Japanese verb in dictionary form as the stem its conjugations share and the kana that may
// follow the stem (empty: anything may, as after an ichidan stem or a noun of a する verb).
struct VerbForm {
  std::u32string stem, next;
};

std::optional<VerbForm> verb_form(const std::u32string& word) {
  if (word.size() < 2 || !std::all_of(word.begin(), word.end(), is_cjk)) return std::nullopt;
  if (word.size() > 2 && word.compare(word.size() - 2, 2, U"する") == 0) return VerbForm{word.substr(0, word.size() - 2), U""};
  // Godan endings and the kana of their conjugations (masu stem, te/ta form, negative, potential).
  static const std::vector<std::pair<char32_t, std::u32string_view>> godan = {
      {U'く', U"かきくけこい"}, {U'ぐ', U"がぎぐげごい"}, {U'す', U"さしすせそ"}, {U'つ', U"たちつてとっ"},
      {U'ぬ', U"なにぬねのん"}, {U'ぶ', U"ばびぶべぼん"}, {U'む', U"まみむめもん"}, {U'う', U"わいうえおっ"}};
  const char32_t last = word.back();
  const std::u32string stem = word.substr(0, word.size() - 1);
  for (const auto& [ending, next] : godan)
    if (last == ending) return VerbForm{stem, std::u32string(next)};
  if (last != U'る') return std::nullopt;
  // An e- or i-row kana before る is an ichidan stem (入れ, 混ぜ, 加え); after a kanji it may be either
  // kind (切る godan, 煮る ichidan), so both kinds' continuations are accepted.
  if (one_of(stem.back(), U"いきぎしじちぢにひびぴみりえけげせぜてでねへべぺめれ")) return VerbForm{stem, U""};
  return VerbForm{stem, U"らりるれろってたまなよず"};
}

// Latin words of the comparable text with their offsets.
struct Word {
  std::string stem;
  size_t position;
};

std::vector<Word> latin_words(const std::u32string& text) {
  std::vector<Word> words;
  for (size_t at = 0; at < text.size();) {
    if (text[at] == U' ' || is_cjk(text[at])) {
      ++at;
      continue;
    }
    size_t end = at;
    while (end < text.size() && text[end] != U' ' && !is_cjk(text[end])) ++end;
    words.push_back({english_stem(to_utf8(text.substr(at, end - at))), at});
    at = end;
  }
  return words;
}

// Best match of `synonym` in `text`: an exact occurrence first (by stems for Latin words, with
// conjugation for a Japanese verb), else an approximate one.
bool find_synonym(const std::u32string& synonym, const std::u32string& text, size_t& position, double& score) {
  const bool cjk = std::any_of(synonym.begin(), synonym.end(), is_cjk);
  // A verb's conjugations share its stem, which is also what an OCR slip is measured against.
  const std::optional<VerbForm> verb = cjk ? verb_form(synonym) : std::nullopt;
  const std::u32string& approximate = verb ? verb->stem : synonym;
  if (cjk) {
    if (verb) {
      for (size_t at = text.find(verb->stem); at != std::u32string::npos; at = text.find(verb->stem, at + 1)) {
        const size_t after = at + verb->stem.size();
        if (verb->next.empty() || (after < text.size() && one_of(text[after], verb->next))) {
          position = at, score = 1.0;
          return true;
        }
      }
    } else if (const size_t at = text.find(synonym); at != std::u32string::npos) {
      position = at, score = 1.0;
      return true;
    }
  } else {
    const std::vector<Word> pattern = latin_words(synonym), words = latin_words(text);
    for (size_t at = 0; !pattern.empty() && at + pattern.size() <= words.size(); ++at) {
      bool same = true;
      for (size_t k = 0; k < pattern.size() && same; ++k) same = words[at + k].stem == pattern[k].stem;
      if (same) {
        position = words[at].position, score = 1.0;
        return true;
      }
    }
  }
  const double needed = required_score(approximate);
  if (needed >= 1.0) return false;
  // Slide a window a little longer than the synonym and keep the best-scoring place.
  double best = 0;
  size_t best_at = 0;
  const size_t window = approximate.size() + 1;
  for (size_t at = 0; at < text.size(); ++at) {
    if (!word_start(text, at) || text[at] != approximate[0]) continue;
    const double value = substring_similarity(approximate, std::u32string_view(text).substr(at, window));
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
  // Longer matches hide shorter ones they contain, and exact matches approximate ones they overlap
  // ("コンロ" is the stove, not corn one edit away).
  std::vector<TermMatch> result;
  for (const Candidate& candidate : found) {
    const bool hidden = std::any_of(found.begin(), found.end(), [&](const Candidate& other) {
      const size_t begin = candidate.match.position, end = begin + candidate.length;
      const size_t other_begin = other.match.position, other_end = other_begin + other.length;
      if (other.length > candidate.length && other_begin <= begin && end <= other_end) return true;
      return other.match.score >= 1.0 && candidate.match.score < 1.0 && other_begin < end && begin < other_end;
    });
    if (!hidden) result.push_back(candidate.match);
  }
  std::stable_sort(result.begin(), result.end(),
                   [](const TermMatch& a, const TermMatch& b) { return a.position < b.position; });
  return result;
}

}  // namespace

Lexicon::Lexicon(std::vector<LexiconEntry> actions, std::vector<LexiconEntry> objects)
    : actions_(std::move(actions)), objects_(std::move(objects)) {}

Lexicon Lexicon::load(const std::filesystem::path& file) {
  const std::string name = file.string();
  const nlohmann::json document = read_json_file(file, "lexicon");
  refuse_unknown_keys(document, {"description", "actions", "objects"}, name, "");
  return Lexicon(read_entries(document, "actions", name), read_entries(document, "objects", name));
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

const LexiconEntry* Lexicon::find_object(std::string_view name) const {
  for (const LexiconEntry& entry : objects_)
    if (entry.name == name) return &entry;
  return nullptr;
}

std::string english_stem(std::string_view word) {
  std::string stem(word);
  const auto ends = [&](std::string_view suffix) {
    return stem.size() > suffix.size() && stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  const auto drop = [&](size_t count) { stem.erase(stem.size() - count); };
  const auto vowel = [](char c) { return c == 'a' || c == 'e' || c == 'i' || c == 'o' || c == 'u'; };
  const auto strip_suffix = [&] {
    if (stem.size() <= 3) return;  // "red", "bus": no suffix to lose
    if (ends("ies") || ends("ied")) {
      drop(3);
      stem += 'y';
    } else if (ends("sses")) {
      drop(2);
    } else if (ends("es") && std::string_view("sxzho").find(stem[stem.size() - 3]) != std::string_view::npos) {
      drop(2);
    } else if (ends("s") && !ends("ss") && !ends("us") && !ends("is")) {
      drop(1);
    } else if (ends("ing") && stem.size() >= 6) {
      drop(3);
    } else if (ends("ed") && stem.size() >= 5) {
      drop(2);
    }
  };
  strip_suffix();
  // "chopp" and "chop", "slic" and "slice" meet.
  if (stem.size() >= 3 && stem.back() == stem[stem.size() - 2] && !vowel(stem.back())) drop(1);
  if (stem.size() > 3 && stem.back() == 'e') drop(1);
  return stem;
}

}  // namespace foonkb
