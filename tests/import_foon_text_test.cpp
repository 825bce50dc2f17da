// The FOON text reader: the dataset's variants, times, and every structural error with file:line.
#include <catch2/catch.hpp>

#include "importers/foon_text.h"
#include "importers/foon_time.h"
#include "src/model/error.h"
#include "src/model/identity.h"
#include "tests/support/files.h"
#include "tests/support/project_files.h"
#include "tests/support/scratch.h"

using namespace foonkb;

namespace {

// A small valid unit: an onion is sliced with a knife.
const std::string kSliceUnit =
    "O299\tonion\t0\nS141\twhole\nO240\tknife\t1\nS16\tclean\nM79\tslice\t0:16\t0:22\nO299\tonion\t0\nS117\tsliced\n//\n";

std::string error_of(const std::string& text, ReadOptions options = {}) {
  try {
    parse_foon_text(text, "bad.txt", options);
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
    return error.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("CRLF, # Source headers and a leading // are read like the plain form") {
  std::string crlf = "# Source:\thttp://example.org/a.mp4\r\n//\r\n";
  for (char c : kSliceUnit) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  ReadResult plain = parse_foon_text(kSliceUnit, "plain.txt");
  ReadResult windows = parse_foon_text(crlf, "crlf.txt");
  REQUIRE(windows.recipe.units.size() == 1);
  FunctionalUnit a = plain.recipe.units[0].unit, b = windows.recipe.units[0].unit;
  canonicalize(a);
  canonicalize(b);
  CHECK(unit_key(a) == unit_key(b));
  CHECK(a.motion == "slice");
  CHECK(a.motion_foon_id == 79);
  CHECK(a.inputs[1].in_motion);
  CHECK(a.inputs[0].node.foon_id == 299);
  CHECK(windows.recipe.source.details_json.find("http://example.org/a.mp4") != std::string::npos);
  CHECK(windows.recipe.units[0].span.line == 3);
  CHECK(windows.recipe.units[0].span.start_seconds == Approx(16.0));
  CHECK(windows.recipe.units[0].span.end_seconds == Approx(22.0));
}

TEST_CASE("contains [..] holds ingredients, lists with spaces, duplicates and trailing commas are sets") {
  const std::string text =
      "O46\tbowl\t0\nS23\tcontains\t[parchment paper]\nO1\tx\t0\nS23\tcontains\t{ Flour ,sugar,flour,,}\n"
      "S19\tcoated\t[olive oil,salt,black pepper]\nM46\tmix*\tAssumed\tassumed\n"
      "O46\tbowl\t0\t17\nS23\tcontains\t{flour, sugar}\n//\n";
  ReadResult result = parse_foon_text(text, "t.txt");
  REQUIRE(result.recipe.units.size() == 1);
  FunctionalUnit unit = result.recipe.units[0].unit;
  canonicalize(unit);
  CHECK(unit.motion == "mix*");
  const ObjectNode& bowl = unit.inputs[0].node;
  REQUIRE(bowl.states.size() == 1);
  CHECK(bowl.states[0].ingredients == std::vector<std::string>{"parchment paper"});
  CHECK(bowl.states[0].related.empty());
  const ObjectNode& x = unit.inputs[1].node;
  REQUIRE(x.states.size() == 2);
  CHECK(x.states[0].label == "coated");
  CHECK(x.states[0].related == "olive oil,salt,black pepper");  // one related object, commas and all
  CHECK(x.states[1].ingredients == std::vector<std::string>{"flour", "sugar"});
  REQUIRE(unit.outputs[0].category_tag);
  CHECK(*unit.outputs[0].category_tag == "17");
  CHECK(!result.recipe.units[0].span.start_seconds);
  CHECK(result.recipe.warnings.empty());  // Assumed is not a warning
}

TEST_CASE("times: m:ss, m:ss:hundredths, h:mm:ss decided from the file, Assume(d)") {
  CHECK(parse_foon_time("1:06", ThreePartTimes::Hundredths).seconds == Approx(66));
  CHECK(parse_foon_time("0:53:75", ThreePartTimes::Hundredths).seconds == Approx(53.75));
  CHECK(parse_foon_time("0:01:20", ThreePartTimes::Hours).seconds == Approx(80));
  CHECK(parse_foon_time("0:53:75", ThreePartTimes::Hours).seconds == Approx(53.75));  // 75 > 59: hundredths
  CHECK(!parse_foon_time("Assume", ThreePartTimes::Hours).seconds);
  CHECK(!parse_foon_time("Assume", ThreePartTimes::Hours).malformed);
  CHECK(parse_foon_time("3:0s7", ThreePartTimes::Hundredths).malformed);
  CHECK(parse_foon_time("1:116", ThreePartTimes::Hundredths).malformed);

  auto with_times = [](const std::string& start, const std::string& end) {
    return "O1\ta\t0\nM2\tcut\t" + start + "\t" + end + "\nO1\ta\t0\nS3\tcut\n//\n";
  };
  // A file that writes only three-part times uses h:mm:ss; one that also writes m:ss, hundredths.
  ReadResult hours = parse_foon_text(with_times("0:01:20", "0:01:22"), "h.txt");
  CHECK(hours.recipe.units[0].span.start_seconds == Approx(80));
  ReadResult hundredths = parse_foon_text(with_times("0:01:20", "0:01:22") + with_times("0:03", "0:04"), "c.txt");
  CHECK(hundredths.recipe.units[0].span.start_seconds == Approx(1.2));

  ReadResult malformed = parse_foon_text(with_times("3:0s7", "3:17"), "m.txt");
  REQUIRE(malformed.recipe.warnings.size() == 1);
  CHECK(malformed.recipe.warnings[0] == "m.txt:2: malformed time '3:0s7' kept as text, without seconds");
  CHECK(malformed.recipe.units[0].span.start_raw == "3:0s7");
  CHECK(!malformed.recipe.units[0].span.start_seconds);
  CHECK(malformed.recipe.units[0].span.end_seconds == Approx(197));

  ReadResult backwards = parse_foon_text(with_times("0:49", "0:41"), "b.txt");
  REQUIRE(backwards.recipe.warnings.size() == 1);
  CHECK(backwards.recipe.warnings[0].find("b.txt:2: end 0:41 before start 0:49") == 0);
  CHECK(!backwards.recipe.units[0].span.start_seconds);
  CHECK(!backwards.recipe.units[0].span.end_seconds);
  CHECK(backwards.recipe.units[0].span.end_raw == "0:41");
}

TEST_CASE("a unit without outputs is skipped, naming file:line") {
  const std::string text = kSliceUnit + "O425\tstove\t0\nS78\toff\nM92\tturn on\tAssumed\tAssumed\n//\n" + kSliceUnit;
  ReadResult result = parse_foon_text(text, "ribs.txt");
  CHECK(result.recipe.units.size() == 2);
  REQUIRE(result.skipped_units.size() == 1);
  CHECK(result.skipped_units[0] == "ribs.txt:9: unit has no output objects");
  CHECK(result.recipe.units[1].span.position == 1);
  CHECK(result.recipe.units[1].span.line == 13);
}

TEST_CASE("structural errors name file:line and what was expected") {
  CHECK(error_of("S1\tsliced\n") == "bad.txt:1: state line before any object line: expected an O line first");
  CHECK(error_of("O1\tbread\t0\n//\n") ==
        "bad.txt:1: a unit without a motion line: expected an M line between its inputs and outputs (the unit ends at line 2)");
  CHECK(error_of("O1\tbread\t0\nM2\tcut\nM3\tcut\nO1\tbread\t0\n//\n") ==
        "bad.txt:3: a second motion line in one unit: expected '//' to end the unit before the next M line");
  CHECK(error_of(kSliceUnit + "X1\twhat\n") ==
        "bad.txt:9: unknown line kind 'X1\twhat': expected an O (object), S (state) or M (motion) line, '//' or '#'");
  CHECK(error_of("O1\tbowl\t0\nS2\tcontains\t{salt, pepper\n") == "bad.txt:2: unbalanced brackets: '{' without '}'");
  CHECK(error_of("O1\tbowl\t0\nS2\tin\tbowl]\n").find("bad.txt:2: expected {ingredients} or [related object]") == 0);
  CHECK(error_of("O1\tbowl\t0\nS2\tin\t]\n") == "bad.txt:2: unbalanced brackets: ']' without its opening bracket");
  CHECK(error_of("O1\tbr\xC3\x28" "ad\t0\n") == "bad.txt:1: the file is not UTF-8: invalid byte at column 6");
  CHECK(error_of("O1\tbread\t2\n") == "bad.txt:1: expected the in-motion flag 0 or 1, found '2'");
  CHECK(error_of("O1\tbread\n") == "bad.txt:1: expected 'O<id> TAB label TAB in-motion flag (0 or 1)'");
  CHECK(error_of("Ox\tbread\t0\n") == "bad.txt:1: expected 'O<number>' at the start of the line, found 'Ox'");
  CHECK(error_of("O1\tbread\t0\nM2\tcut\nS3\tsliced\n").find("bad.txt:3: state line after the motion line") == 0);
}

TEST_CASE("skipping bad units reads the rest of the file and lists each unit it skipped") {
  const std::string text = kSliceUnit + "O1\tbowl\t0\nS2\tcontains\t{salt\nM3\tmix\nO1\tbowl\t0\n//\n" + kSliceUnit +
                           "O1\tbread\t0\nM2\tcut\nM3\tcut\nO1\tbread\t0\n//\n" + "O1\tbread\t0\n//\n";
  ReadResult result = parse_foon_text(text, "mixed.txt", ReadOptions{true});
  CHECK(result.recipe.units.size() == 2);
  REQUIRE(result.skipped_units.size() == 3);
  CHECK(result.skipped_units[0] == "mixed.txt:10: unbalanced brackets: '{' without '}'");
  CHECK(result.skipped_units[1].find("mixed.txt:24: a second motion line") == 0);
  CHECK(result.skipped_units[2].find("mixed.txt:27: a unit without a motion line") == 0);
}

TEST_CASE("a file is a source: kind foon-text, name = stem, hash of the bytes") {
  const auto folder = test::scratch_folder("import_text_source");
  const auto path = test::write_file(folder / "onion.txt", kSliceUnit);
  ReadResult result = read_foon_text(path);
  CHECK(result.recipe.source.kind == "foon-text");
  CHECK(result.recipe.source.name == "onion");
  CHECK(result.recipe.source.path == path.string());
  CHECK(result.recipe.source.content_hash.rfind("fnv1a64:", 0) == 0);
  test::write_file(folder / "other.txt", kSliceUnit + "\n");
  CHECK(read_foon_text(folder / "other.txt").recipe.source.content_hash != result.recipe.source.content_hash);
  CHECK(read_foon_text(test::write_file(folder / "same.txt", kSliceUnit)).recipe.source.content_hash ==
        result.recipe.source.content_hash);
}

TEST_CASE("the project's own recipes import") {
  for (const char* name : {"gyudon", "peanut_butter_sandwich", "miso_soup", "scrambled_eggs"}) {
    ReadResult result = read_foon_text(test::project_recipe(name));
    INFO(name);
    CHECK(result.recipe.units.size() >= 3);
    CHECK(result.skipped_units.empty());
    CHECK(result.recipe.warnings.empty());
    size_t tags = 0;
    for (const auto& occurrence : result.recipe.units)
      for (const auto& output : occurrence.unit.outputs) tags += output.category_tag.has_value();
    CHECK(tags == 1);
  }
}
