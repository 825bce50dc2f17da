#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

#include "src/model/error.h"
#include "src/model/json_schema.h"

using namespace foonkb;
using nlohmann::json;

namespace {

// Debian's json-schema-test-suite package (a declared dependency of the project).
const std::filesystem::path kSuite = "/usr/share/json-schema-test-suite/tests/draft7";

// The draft-07 keyword files JsonSchema does not claim, each with the reason.
const std::set<std::string> kUnsupported = {
    "definitions.json",  // validates against the remote draft-07 meta-schema
    "ref.json",          // includes a remote meta-schema $ref and $id-based resolution
    "refRemote.json",    // remote $ref (http://localhost:1234/...)
};

}  // namespace

TEST_CASE("every case of the supported draft-07 keyword files passes") {
  REQUIRE(std::filesystem::is_directory(kSuite));
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(kSuite))
    if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::size_t passed = 0, total = 0, claimed_files = 0;
  for (const auto& file : files) {
    std::string name = file.filename().string();
    if (kUnsupported.count(name)) {
      std::cout << "json-schema-test-suite draft7 " << name << ": skipped (unsupported)\n";
      continue;
    }
    ++claimed_files;
    std::ifstream stream(file);
    json groups = json::parse(stream);
    std::size_t file_passed = 0, file_total = 0;
    for (const json& group : groups) {
      JsonSchema schema(group.at("schema"), name);
      for (const json& test : group.at("tests")) {
        bool valid = schema.accepts(test.at("data"));
        ++file_total;
        if (valid == test.at("valid").get<bool>()) ++file_passed;
        else
          FAIL_CHECK(name << ": " << group.at("description").get<std::string>() << " / "
                          << test.at("description").get<std::string>() << ": expected "
                          << (valid ? "invalid" : "valid"));
      }
    }
    std::cout << "json-schema-test-suite draft7 " << name << ": " << file_passed << "/" << file_total << "\n";
    CHECK(file_total > 0);
    passed += file_passed;
    total += file_total;
  }
  std::cout << "json-schema-test-suite draft7: " << passed << "/" << total << " cases in " << claimed_files
            << " files\n";
  CHECK(claimed_files >= 30);
  CHECK(passed == total);
}

TEST_CASE("violations carry the JSON pointer of the offending value") {
  JsonSchema schema(json::parse(R"({
    "type": "object", "required": ["steps"], "additionalProperties": false,
    "properties": {"steps": {"type": "array", "items": {"$ref": "#/$defs/step"}}},
    "$defs": {"step": {"type": "object", "required": ["motion", "hand"],
      "properties": {"motion": {"type": "string"}, "hand": {"enum": ["Left hand", "Right hand"]}}}}
  })"));
  json plan = json::parse(R"({"steps": [{"motion": "Pick", "hand": "Right hand"}, {"motion": 3, "hand": "Third hand"},
                                        {"hand": "Left hand"}], "notes~/x": 1})");
  std::map<std::string, std::string> by_path;
  for (const auto& violation : schema.validate(plan)) by_path[violation.path] = violation.message;
  REQUIRE(by_path.size() == 4);
  CHECK(by_path["/steps/1/motion"] == "expected string, got integer");
  CHECK(by_path["/steps/1/hand"].find("\"Third hand\" is not one of") == 0);
  CHECK(by_path["/steps/2/motion"] == "required property is missing");
  CHECK(by_path["/notes~0~1x"] == "property \"notes~/x\" is not allowed");
}

TEST_CASE("require_valid throws BadInput naming the file and the path") {
  JsonSchema schema(json::parse(R"({"properties": {"steps": {"type": "array", "maxItems": 1}}})"));
  CHECK_NOTHROW(schema.require_valid(json::parse(R"({"steps": [1]})"), "plan.json"));
  try {
    schema.require_valid(json::parse(R"({"steps": [1, 2]})"), "plan.json");
    FAIL("no error thrown");
  } catch (const Error& error) {
    CHECK(error.kind() == ErrorKind::BadInput);
    CHECK(error.where().file == "plan.json");
    CHECK(error.where().field == "/steps");
    CHECK(std::string(error.what()) == "plan.json: /steps: must have at most 1 items, has 2");
  }
}

TEST_CASE("oneOf names the closest alternative's problem") {
  JsonSchema schema(json::parse(R"({"oneOf": [{"type": "object", "required": ["a"]}, {"type": "string"}]})"));
  auto violations = schema.validate(json::object({{"b", 1}}));
  REQUIRE(violations.size() == 1);
  CHECK(violations[0].message == "matches none of the 2 alternatives in oneOf (closest: /a: required property is missing)");
}

TEST_CASE("draft 2020-12 prefixItems, and $ref siblings under 2020-12") {
  JsonSchema tuple(json::parse(R"({"prefixItems": [{"type": "string"}, {"type": "integer"}], "items": false})"));
  CHECK(tuple.accepts(json::parse(R"(["a", 1])")));
  CHECK_FALSE(tuple.accepts(json::parse(R"(["a", "b"])")));
  CHECK_FALSE(tuple.accepts(json::parse(R"(["a", 1, 2])")));
  const char* with_sibling = R"({"$schema": "%s", "$defs": {"n": {"type": "integer"}}, "$ref": "#/$defs/n", "minimum": 5})";
  char text[256];
  std::snprintf(text, sizeof text, with_sibling, "https://json-schema.org/draft/2020-12/schema");
  CHECK_FALSE(JsonSchema(json::parse(text)).accepts(3));
  std::snprintf(text, sizeof text, with_sibling, "http://json-schema.org/draft-07/schema#");
  CHECK(JsonSchema(json::parse(text)).accepts(3));
}

TEST_CASE("malformed schemas are refused when compiled") {
  auto refused = [](const char* text, const std::string& path_part) {
    try {
      JsonSchema(json::parse(text), "s.json");
    } catch (const Error& error) {
      CHECK(error.kind() == ErrorKind::BadInput);
      CHECK(error.where().file == "s.json");
      CHECK(std::string(error.what()).find(path_part) != std::string::npos);
      return true;
    }
    return false;
  };
  CHECK(refused(R"({"properties": {"a": {"pattern": "(["}}})", "/properties/a/pattern"));
  CHECK(refused(R"({"items": {"$ref": "#/$defs/missing"}})", "does not resolve"));
  CHECK(refused(R"({"$ref": "http://example.com/schema"})", "not local"));
  CHECK(refused(R"({"type": "float"})", "unknown type"));
  CHECK(refused(R"({"properties": 3})", "/properties"));
}

TEST_CASE("a $ref cycle that consumes nothing is reported, not a crash") {
  JsonSchema schema(json::parse(R"({"$ref": "#"})"));
  auto violations = schema.validate(1);
  REQUIRE(violations.size() == 1);
  CHECK(violations[0].message.find("recursion") != std::string::npos);
}
