// Lexicon: the words for the allowed actions and for the kitchen's objects, in English and
// Japanese, with synonyms (data/lexicon.json). It finds which actions and objects a subtitle
// talks about: "フライパンで牛肉を炒める" -> Cook; frying pan, beef. Matching is text similarity,
// not exact spelling, so an OCR slip ("sauee") still finds its word: a synonym matches where some
// substring of the subtitle is within the synonym's edit-distance budget. Where matches overlap,
// the longer synonym wins ("フライパン" is a frying pan, not bread).
//
// File format: {"actions":[{"name":"Cut","status":"cut","eng":["cut","chop"],"jpn":["切る","刻む"]}],
//               "objects":[{"name":"onion","eng":["onion"],"jpn":["玉ねぎ","たまねぎ"]}]}
// "status" is the cooking status an action leaves its object in; "prepared" the status an object
// must have when it goes into a cooking vessel (both optional).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

namespace foonkb {

struct LexiconEntry {
  std::string name;    // the canonical action or object name
  std::string status;    // actions: the status it produces ("cut"), may be empty
  std::string prepared;  // objects: the status it goes into a cooking vessel in ("cut"), may be empty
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

  // Matches in `text`, in order of position, one per entry (its best).
  std::vector<TermMatch> actions(std::string_view text) const;
  std::vector<TermMatch> objects(std::string_view text) const;

  const std::vector<LexiconEntry>& action_entries() const { return actions_; }
  const std::vector<LexiconEntry>& object_entries() const { return objects_; }
  const LexiconEntry* find_action(std::string_view name) const;

 private:
  std::vector<LexiconEntry> actions_, objects_;
};

// The default lexicon: $FOONKB_LEXICON, else $FOONKB_DATA_DIR/lexicon.json, else the source
// tree's data/lexicon.json.
std::filesystem::path default_lexicon_path();

}  // namespace foonkb
