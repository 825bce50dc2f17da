// Lexicon: the words for the allowed actions and for kitchen objects, in English and Japanese,
// with synonyms (data/lexicon.json: general cooking words, not one video's). It finds which actions
// and objects a subtitle talks about: "フライパンで牛肉を炒めます" -> Cook; frying pan, beef.
// Inflections meet their word without a list of forms: English words are compared by their stems
// (-s/-es/-ies, -ed/-ied, -ing, a doubled final consonant and a final e dropped: "chopped",
// "chopping", "chops" are "chop"; "tomatoes" is "tomato"), and a Japanese verb written in its
// dictionary form matches its conjugations (切る: 切り, 切って, 切ります; 入れる: 入れて, 入れます;
// 加熱する: 加熱し, 加熱して). An OCR slip ("sauee") still finds its word: a synonym matches where
// some substring of the subtitle is within the synonym's edit-distance budget. Where matches overlap,
// the longer synonym wins ("フライパン" is a frying pan, not bread).
//
// File format: {"actions":[{"name":"Cut","status":"cut","eng":["cut","chop"],"jpn":["切る","刻む"]}],
//               "objects":[{"name":"beef","kind":"meat","eng":["beef"],"jpn":["牛肉"]}]}
// "status" is the cooking status an action leaves its object in; "kind" the general word an object
// is one of ("meat", "seasoning"), which a subtitle may use for it (both optional).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace foonkb {

struct LexiconEntry {
  std::string name;    // the canonical action or object name
  std::string status;  // actions: the status it produces ("cut"), may be empty
  std::string kind;    // objects: the general word it is one of ("meat"), may be empty
  std::vector<std::string> synonyms;  // every language
};

struct TermMatch {
  std::string name;     // entry name
  std::string synonym;  // the synonym that matched
  size_t position = 0;  // code-point offset of the match in the comparable subtitle
  double score = 0;     // similarity, 1 for an exact match
};

// {"name", "synonym", "position", "score"}, as scenes.json holds a scene's matches.
void to_json(nlohmann::json& json, const TermMatch& match);
void from_json(const nlohmann::json& json, TermMatch& match);

class Lexicon {
 public:
  // Reads and checks a lexicon file: Error(BadInput) naming the file and the JSON path.
  static Lexicon load(const std::filesystem::path& file);
  Lexicon() = default;
  Lexicon(std::vector<LexiconEntry> actions, std::vector<LexiconEntry> objects);

  // Matches in `text`, in order of position, one per entry (its best).
  std::vector<TermMatch> actions(std::string_view text) const;
  std::vector<TermMatch> objects(std::string_view text) const;

  const std::vector<LexiconEntry>& action_entries() const { return actions_; }
  const std::vector<LexiconEntry>& object_entries() const { return objects_; }
  const LexiconEntry* find_action(std::string_view name) const;
  const LexiconEntry* find_object(std::string_view name) const;

 private:
  std::vector<LexiconEntry> actions_, objects_;
};

// The default lexicon: $FOONKB_LEXICON, else $FOONKB_DATA_DIR/lexicon.json, else the source
// tree's data/lexicon.json.
std::filesystem::path default_lexicon_path();

// The stem an English word is compared by: "chopped" -> "chop", "slices" -> "slic", "berries" -> "berry".
std::string english_stem(std::string_view word);

}  // namespace foonkb
