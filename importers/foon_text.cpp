// Reading rules, from the 100 files of the FOON-111 corpus:
// - lines end in LF or CRLF; a leading UTF-8 byte-order mark is dropped; blank lines are ignored;
// - "//" ends a unit (a file may or may not start with one); "#" starts a comment;
// - O<id> TAB label TAB in-motion(0|1) [TAB category tag]: the tag marks the recipe's goal;
// - S<id> TAB label [TAB {ingredient, ...}] [TAB [related object]]; after "contains" a [...]
//   holds ingredients too; a related object may contain commas ("coated [olive oil,salt]");
// - M<id> TAB label [TAB start TAB end] (times: see foon_time.h), between inputs and outputs;
// - a unit without outputs is left out (listed in skipped_units with its file:line);
//   structural errors name file:line and what was expected.
#include "importers/foon_text.h"

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "importers/foon_time.h"
#include "importers/recipe_reader.h"
#include "src/model/error.h"
#include "src/model/identity.h"
#include "src/model/input_limits.h"
#include "src/model/input_text.h"
#include "src/model/text.h"

namespace foonkb {
namespace {

std::vector<std::string_view> split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  size_t begin = 0;
  while (true) {
    size_t end = text.find(separator, begin);
    parts.push_back(text.substr(begin, end == std::string_view::npos ? std::string_view::npos : end - begin));
    if (end == std::string_view::npos) return parts;
    begin = end + 1;
  }
}

// A structural error in the current unit.
struct BadUnit {
  int line;
  std::string message;
};

// The dataset id after the line kind letter: "O48" -> 48; "O" alone -> -1. An id past
// limits::kDatasetId is refused: it would wrap.
int foon_id(std::string_view field, int line) {
  std::int64_t id = 0;
  if (field.size() == 1) return -1;
  for (char c : field.substr(1)) {
    if (c < '0' || c > '9')
      throw BadUnit{line, "expected '" + std::string(1, field[0]) + "<number>' at the start of the line, found '" +
                              std::string(field.substr(0, 40)) + "'"};
    id = id * 10 + (c - '0');
    if (id > limits::kDatasetId)
      throw BadUnit{line, "the id " + std::string(field.substr(0, 40)) + (field.size() > 40 ? "..." : "") +
                              " is out of range (at most " + std::to_string(limits::kDatasetId) + ")"};
  }
  return static_cast<int>(id);
}

// A label the importer keeps must pass the model's rules (src/model/input_text.h).
std::string checked_label(std::string_view text, LabelRole role, const char* what, int line) {
  if (auto problem = label_problem(text, role)) throw BadUnit{line, std::string(what) + ": " + *problem};
  return std::string(trim(text));
}

// The {..} and [..] groups after a state label.
void parse_state_groups(std::string_view rest, State& state, int line) {
  const bool contains = normalize_label(state.label) == "contains";
  bool had_related = false;
  size_t i = 0;
  while (true) {
    while (i < rest.size() && (rest[i] == ' ' || rest[i] == '\t')) ++i;
    if (i == rest.size()) return;
    const char open = rest[i];
    if (open != '{' && open != '[') {
      if (open == '}' || open == ']')
        throw BadUnit{line, std::string("unbalanced brackets: '") + open + "' without its opening bracket"};
      throw BadUnit{line, "expected {ingredients} or [related object] after the state label, found '" +
                              std::string(rest.substr(i)) + "'"};
    }
    const char close = open == '{' ? '}' : ']';
    const size_t end = rest.find_first_of("{}[]", i + 1);
    if (end == std::string_view::npos || rest[end] != close)
      throw BadUnit{line, std::string("unbalanced brackets: '") + open + "' without '" + close + "'"};
    const std::string_view inside = rest.substr(i + 1, end - i - 1);
    if (open == '{' || contains) {
      for (std::string_view ingredient : split(inside, ','))
        state.ingredients.push_back(checked_label(ingredient, LabelRole::Ingredient, "ingredient", line));
    } else {
      if (had_related) throw BadUnit{line, "a state has one related object, found a second [...]"};
      state.related = checked_label(inside, LabelRole::Related, "related object", line);
      had_related = true;
    }
    i = end + 1;
  }
}

class Parser {
 public:
  Parser(const std::string& file, const ReadOptions& options, ReadResult& result)
      : file_(file), options_(options), result_(result) {}

  void parse(std::string_view text) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    std::vector<std::string_view> lines = split(text, '\n');
    if (!lines.empty() && lines.back().empty()) lines.pop_back();
    for (std::string_view& line : lines)
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    three_part_ = ThreePartTimes::Hours;
    for (std::string_view line : lines)
      if (!line.empty() && line[0] == 'M') {
        auto fields = split(line, '\t');
        for (size_t f = 2; f < fields.size() && f < 4; ++f)
          if (is_two_part_time(trim(fields[f]))) three_part_ = ThreePartTimes::Hundredths;
      }
    for (size_t i = 0; i < lines.size(); ++i) {
      const int number = static_cast<int>(i) + 1;
      try {
        line(lines[i], number);
      } catch (const BadUnit& bad) {
        if (!options_.skip_bad_units) throw Error(ErrorKind::BadInput, bad.message, {file_, bad.line});
        result_.skipped_units.push_back(file_ + ":" + std::to_string(bad.line) + ": " + bad.message);
        unit_ = {};
        skipping_ = lines[i].substr(0, 2) != "//";  // the rest of the bad unit, up to its "//"
      }
    }
    try {
      end_unit(static_cast<int>(lines.size()));
    } catch (const BadUnit& bad) {
      if (!options_.skip_bad_units) throw Error(ErrorKind::BadInput, bad.message, {file_, bad.line});
      result_.skipped_units.push_back(file_ + ":" + std::to_string(bad.line) + ": " + bad.message);
    }
    if (!sources_.empty()) result_.recipe.source.details_json = nlohmann::json{{"sources", sources_}}.dump();
  }

 private:
  struct OpenUnit {
    bool started = false;
    int first_line = 0;
    bool has_motion = false;
    bool has_object = false;  // an object on the current side (the one states attach to)
    UnitOccurrence occurrence;
  };

  void warn(int line, const std::string& text) { result_.recipe.warnings.push_back(file_ + ":" + std::to_string(line) + ": " + text); }

  void line(std::string_view text, int number) {
    if (auto problem = line_problem(text)) throw BadUnit{number, problem->message};
    if (trim(text).empty()) return;
    if (text.substr(0, 2) == "//") {
      if (skipping_) {
        skipping_ = false;
        return;
      }
      end_unit(number);
      return;
    }
    if (text[0] == '#') {
      std::string_view comment = trim(text.substr(1));
      if (comment.substr(0, 7) == "Source:") sources_.emplace_back(trim(comment.substr(7)));
      return;
    }
    if (skipping_) return;
    if (!unit_.started) unit_ = OpenUnit{true, number};
    switch (text[0]) {
      case 'O': return object_line(text, number);
      case 'S': return state_line(text, number);
      case 'M': return motion_line(text, number);
      default:
        throw BadUnit{number, "unknown line kind '" + std::string(text.substr(0, 12)) +
                                  "': expected an O (object), S (state) or M (motion) line, '//' or '#'"};
    }
  }

  // Fields after the first, trailing empty ones dropped (editors leave trailing tabs).
  static std::vector<std::string_view> fields_of(std::string_view text) {
    std::vector<std::string_view> fields = split(text, '\t');
    while (fields.size() > 1 && trim(fields.back()).empty()) fields.pop_back();
    return fields;
  }

  void object_line(std::string_view text, int number) {
    auto fields = fields_of(text);
    UnitObject object;
    object.node.foon_id = foon_id(fields[0], number);
    if (fields.size() < 3 || trim(fields[1]).empty())
      throw BadUnit{number, "expected 'O<id> TAB label TAB in-motion flag (0 or 1)'"};
    if (fields.size() > 4) throw BadUnit{number, "an O line has at most 4 fields (id, label, in-motion flag, category tag)"};
    object.node.label = checked_label(fields[1], LabelRole::Object, "object label", number);
    // "00" occurs in the corpus: the flag is read as a number, which must be 0 or 1.
    const std::string_view flag = trim(fields[2]);
    const size_t digits = flag.find_first_not_of('0');
    const std::string_view value = digits == std::string_view::npos ? "0" : flag.substr(digits);
    if (flag.empty() || flag.find_first_not_of("01") != std::string_view::npos || value.size() > 1)
      throw BadUnit{number, "expected the in-motion flag 0 or 1, found '" + std::string(flag) + "'"};
    object.in_motion = value == "1";
    if (fields.size() == 4) object.category_tag = checked_label(fields[3], LabelRole::Object, "category tag", number);
    auto& side = unit_.has_motion ? unit_.occurrence.unit.outputs : unit_.occurrence.unit.inputs;
    side.push_back(std::move(object));
    unit_.has_object = true;
  }

  void state_line(std::string_view text, int number) {
    if (!unit_.has_object)
      throw BadUnit{number, unit_.has_motion ? "state line after the motion line before any output object: expected an O line first"
                                             : "state line before any object line: expected an O line first"};
    auto fields = fields_of(text);
    State state;
    state.foon_id = foon_id(fields[0], number);
    std::string_view label = fields.size() > 1 ? fields[1] : std::string_view();
    std::string rest;
    // A label written with its group in the same field ("contains {a}") splits at the bracket.
    if (size_t bracket = label.find_first_of("{}[]"); bracket != std::string_view::npos) {
      rest = std::string(label.substr(bracket));
      label = label.substr(0, bracket);
    }
    if (trim(label).empty()) throw BadUnit{number, "expected 'S<id> TAB state label'"};
    state.label = checked_label(label, LabelRole::State, "state label", number);
    for (size_t f = 2; f < fields.size(); ++f) (rest += '\t') += fields[f];
    parse_state_groups(rest, state, number);
    auto& side = unit_.has_motion ? unit_.occurrence.unit.outputs : unit_.occurrence.unit.inputs;
    side.back().node.states.push_back(std::move(state));
  }

  void motion_line(std::string_view text, int number) {
    if (unit_.has_motion)
      throw BadUnit{number, "a second motion line in one unit: expected '//' to end the unit before the next M line"};
    auto fields = fields_of(text);
    FunctionalUnit& unit = unit_.occurrence.unit;
    unit.motion_foon_id = foon_id(fields[0], number);
    if (fields.size() < 2 || trim(fields[1]).empty() || fields.size() > 4)
      throw BadUnit{number, "expected 'M<id> TAB motion label [TAB start TAB end]'"};
    unit.motion = checked_label(fields[1], LabelRole::Motion, "motion label", number);
    UnitSpan& span = unit_.occurrence.span;
    span.start_raw = fields.size() > 2 ? std::string(trim(fields[2])) : "";
    span.end_raw = fields.size() > 3 ? std::string(trim(fields[3])) : "";
    ParsedTime start = parse_foon_time(span.start_raw, three_part_), end = parse_foon_time(span.end_raw, three_part_);
    for (const auto& [time, raw] : {std::pair{&start, &span.start_raw}, {&end, &span.end_raw}})
      if (time->malformed) warn(number, "malformed time '" + *raw + "' kept as text, without seconds");
    if (start.seconds && end.seconds && *end.seconds < *start.seconds) {
      warn(number, "end " + span.end_raw + " before start " + span.start_raw + ": times kept as text, without seconds");
      start.seconds.reset();
      end.seconds.reset();
    }
    span.start_seconds = start.seconds;
    span.end_seconds = end.seconds;
    unit_.has_motion = true;
    unit_.has_object = false;  // states now attach to output objects
  }

  void end_unit(int number) {
    OpenUnit unit = std::move(unit_);
    unit_ = {};
    if (!unit.started) return;
    if (!unit.has_motion)
      throw BadUnit{unit.first_line, "a unit without a motion line: expected an M line between its inputs and outputs (the unit ends at line " +
                                         std::to_string(number) + ")"};
    if (unit.occurrence.unit.outputs.empty()) {
      result_.skipped_units.push_back(file_ + ":" + std::to_string(unit.first_line) + ": unit has no output objects");
      return;
    }
    unit.occurrence.span.line = unit.first_line;
    unit.occurrence.span.position = static_cast<int>(result_.recipe.units.size());
    result_.recipe.units.push_back(std::move(unit.occurrence));
  }

  const std::string& file_;
  const ReadOptions& options_;
  ReadResult& result_;
  ThreePartTimes three_part_ = ThreePartTimes::Hundredths;
  OpenUnit unit_;
  bool skipping_ = false;
  std::vector<std::string> sources_;
};

}  // namespace

ReadResult parse_foon_text(std::string_view bytes, const std::string& file, const ReadOptions& options) {
  ReadResult result;
  Parser(file, options, result).parse(bytes);
  return result;
}

ReadResult read_foon_text(const std::filesystem::path& path, const ReadOptions& options) {
  return read_recipe_with(parse_foon_text, "foon-text", path, options);
}

}  // namespace foonkb
