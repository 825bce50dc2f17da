// The core's defences against hostile input (issue 14): the linear pattern matcher behind JSON
// Schema's "pattern", the one JSON reader with its paths and limits, and the text and label rules
// every importer and the LLM reply parser share.
#include <catch2/catch.hpp>

#include "src/model/error.h"
#include "src/model/input_file.h"
#include "src/model/input_limits.h"
#include "src/model/input_text.h"
#include "src/model/json_schema.h"
#include "src/model/pattern.h"

using namespace foonkb;
using nlohmann::json;

namespace {

Error error_of(const std::function<void()>& run) {
  try {
    run();
  } catch (const Error& error) {
    return error;
  }
  FAIL("no error");
  return Error(ErrorKind::Failed, "");
}

}  // namespace

TEST_CASE("Pattern matches the ECMAScript subset schemas use, as regex_search does") {
  const Pattern variable("^\\?[A-Za-z_][A-Za-z0-9_]*$");
  CHECK(variable.search("?hand"));
  CHECK(variable.search("?_x9"));
  CHECK_FALSE(variable.search("hand"));
  CHECK_FALSE(variable.search("?9x"));
  CHECK_FALSE(variable.search("?a-b"));
  const Pattern lower("^[^A-Z*]+$");
  CHECK(lower.search("玉ねぎ, sliced"));
  CHECK_FALSE(lower.search("Onion"));
  CHECK_FALSE(lower.search("a*b"));
  CHECK_FALSE(lower.search(""));
  CHECK(Pattern("b+c").search("aabbbcd"));  // unanchored
  CHECK(Pattern("^(ab|cd){2,3}$").search("abcdab"));
  CHECK_FALSE(Pattern("^(ab|cd){2,3}$").search("ab"));
  CHECK_FALSE(Pattern("^(ab|cd){2,3}$").search("abcdabcd"));
  CHECK(Pattern("^\\d{3}-\\w+\\s?$").search("123-abc "));
  CHECK(Pattern("^(?:x|y)*z?$").search("xyxy"));
  CHECK(Pattern("^a.c$").search("a玉c"));
  CHECK(Pattern("^[\\u0041-\\x43]+$").search("ABC"));
  CHECK(Pattern("^[a\\-z]$").search("-"));
  CHECK(Pattern("a{,2}").search("a{,2}"));  // not a quantifier: literal braces
  for (const char* bad : {"([", "(a", "a)", "*a", "a{3,1}", "(?=a)", "\\1", "\\b", "[z-a]"})
    CHECK_THROWS_AS(Pattern(bad), std::invalid_argument);
}

TEST_CASE("Pattern takes time linear in the text: 50,000 characters, nested stars, no stack overflow") {
  const std::string long_name = "?" + std::string(50000, 'a');
  CHECK(Pattern("^\\?[A-Za-z_][A-Za-z0-9_]*$").search(long_name));
  CHECK_FALSE(Pattern("^\\?[A-Za-z_][A-Za-z0-9_]*$").search(long_name + "!"));
  // (a*)*b backtracks exponentially in std::regex on "aaaa...": here one pass.
  CHECK_FALSE(Pattern("(a*)*b").search(std::string(100000, 'a')));
  CHECK(Pattern("(a|aa)+$").search(std::string(100000, 'a')));
}

TEST_CASE("the JSON Schema pattern check of a 50,000-character value gives a violation, no crash") {
  const JsonSchema schema(json::parse(R"({"properties": {"name": {"type": "string", "pattern": "^\\?[A-Za-z_][A-Za-z0-9_]*$"}},
                                         "patternProperties": {"^x[0-9]+$": {"type": "integer"}}})"));
  const auto violations = schema.validate({{"name", "?" + std::string(50000, 'a') + "-"}, {"x" + std::string(50000, '1'), "no"}});
  REQUIRE(violations.size() == 2);
  CHECK(violations[0].path == "/name");
  CHECK(violations[1].message == "expected integer, got string");
}

TEST_CASE("parse_json names the file and JSON path of every refusal, and the limit") {
  const auto where = [](const std::string& text) {
    const Error error = error_of([&] { parse_json(text, "in.json"); });
    CHECK(error.kind() == ErrorKind::BadInput);
    CHECK(error.where().file == "in.json");
    return error.where().field + " " + error.message();
  };
  CHECK(where(R"({"a": [1, 2, 1e400]})") == "/a/2 JSON value refused: not a finite number: number overflow parsing '1e400' (the range is +-1e15)");
  CHECK(where(R"({"a": {"b/c": -1e308}})") == "/a/b~1c JSON value refused: the number -1e+308 is outside the range of +-1e15");
  CHECK(where(R"([18446744073709551615])") == "/0 JSON value refused: the number 18446744073709551615 is outside the range of +-1e15");
  CHECK(where(R"({"label": "a\u0000b"})").rfind("/label JSON value refused: a string with NUL", 0) == 0);
  CHECK(where(R"({"a\u001bb": 1})").rfind("/a\x1b" "b JSON value refused: a key", 0) == 0);
  CHECK(where(std::string(limits::kJsonDepth + 1, '[') + std::string(limits::kJsonDepth + 1, ']'))
            .find("nested deeper than the limit of 64") != std::string::npos);
  CHECK(where(R"({"a": [1, }])").rfind(" not valid JSON: parse error at line 1", 0) == 0);
  // At the limits themselves, accepted.
  CHECK(parse_json(std::string(limits::kJsonDepth, '[') + std::string(limits::kJsonDepth, ']'), "ok.json").is_array());
  CHECK(parse_json("[1e15, -1e15, \"tab\\tand\\nline\"]", "ok.json").size() == 3);
}

TEST_CASE("line_problem and require_clean_lines refuse what no line-oriented input may hold") {
  CHECK_FALSE(line_problem("O1\tonion\t0"));
  CHECK_FALSE(line_problem("玉ねぎ 🧅"));
  CHECK(line_problem("a\xED\xA0\x80")->column == 2);           // surrogate
  CHECK(line_problem("ab\xF4\x90\x80\x80")->column == 3);      // past U+10FFFF
  CHECK(line_problem("\xC0\xAF")->column == 1);                // overlong
  CHECK(line_problem(std::string("a\0b", 3))->message.find("control character 0x00") == 0);
  CHECK(line_problem("a\xC2\x85")->message.find("control character 0x85") == 0);  // C1 (NEL)
  CHECK(line_problem("a\x7F")->message.find("control character 0x7F") == 0);
  CHECK(line_problem(std::string(limits::kLineBytes + 1, 'a'))->message.find("longer than the limit of 65536") != std::string::npos);
  CHECK_FALSE(line_problem(std::string(limits::kLineBytes, 'a')));
  CHECK_NOTHROW(require_clean_lines("a\r\nb\nc", "f.txt"));
  const Error lone_cr = error_of([] { require_clean_lines("a\nb\rc\n", "f.txt"); });
  CHECK(lone_cr.where().line == 2);
  CHECK(lone_cr.message().find("a carriage return without a line feed at column 2") == 0);
}

TEST_CASE("label_problem accepts exactly what the FOON text export writes back") {
  CHECK_FALSE(label_problem("salt, pepper", LabelRole::Object));
  CHECK_FALSE(label_problem("plate {x} [y]", LabelRole::Object));
  CHECK_FALSE(label_problem("\"quoted\" 玉ねぎ", LabelRole::State));
  CHECK_FALSE(label_problem("olive oil, salt", LabelRole::Related));
  CHECK_FALSE(label_problem("", LabelRole::Ingredient));
  CHECK(label_problem("salt, pepper", LabelRole::Ingredient));
  CHECK(label_problem("sliced{x}", LabelRole::State));
  CHECK(label_problem("plate] [x", LabelRole::Related));
  CHECK(label_problem(" ", LabelRole::State));
  CHECK(label_problem("", LabelRole::Motion));
  CHECK(label_problem("a\tb", LabelRole::Object));
  CHECK(label_problem(std::string(limits::kLabelBytes + 1, 'a'), LabelRole::Object));
  CHECK_FALSE(label_problem(std::string(limits::kLabelBytes, 'a'), LabelRole::Object));
}
