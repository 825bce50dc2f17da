// JsonSchema: a JSON Schema compiled once, then used to check documents; every violation comes back
// with the JSON pointer of the offending value ("/steps/3/hand") and a message.
//
// Dialect: draft-07, plus the draft 2020-12 spellings $defs, prefixItems, dependentRequired and
// dependentSchemas. Keywords: type, enum, const, properties, patternProperties, additionalProperties,
// required, dependencies, propertyNames, min/maxProperties, items (one schema or an array),
// additionalItems, contains, min/maxItems, uniqueItems, minimum, maximum, exclusiveMinimum,
// exclusiveMaximum, multipleOf, min/maxLength (code points), pattern (src/model/pattern.h: the ECMAScript subset, unanchored, linear time),
// allOf, anyOf, oneOf, not, if/then/else, boolean schemas, and $ref to this document ("#",
// "#/$defs/x", "#/definitions/x", any JSON pointer). Under draft-07 a $ref hides its sibling keywords;
// under a 2019-09/2020-12 "$schema" they apply too. Not supported: remote $ref, $id-based resolution,
// $anchor. "format" and annotations are ignored.
#pragma once

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/model/embedded_text.h"

namespace foonkb {

struct SchemaViolation {
  std::string path;     // JSON pointer into the checked document; "" is the whole document
  std::string message;  // what is wrong, e.g. "expected string, got number"
};

class JsonSchema {
 public:
  // Compiles `schema`; a malformed schema (bad regex, $ref that does not resolve, a keyword of the
  // wrong type) throws Error(BadInput) naming `name` and the schema path.
  explicit JsonSchema(nlohmann::json schema, std::string name = "schema");
  // Reads and compiles a schema file; I/O and parse errors throw Error naming the file.
  static JsonSchema load(const std::filesystem::path& file);
  // A schema built into the program, compiled on its first use and kept; errors name its file.
  static const JsonSchema& embedded(const EmbeddedText& schema);

  const nlohmann::json& document() const;

  // Every violation, in the order the schema walk meets them; empty means valid.
  std::vector<SchemaViolation> validate(const nlohmann::json& instance) const;
  bool accepts(const nlohmann::json& instance) const { return validate(instance).empty(); }

  // Throws Error(BadInput, message, Location{file, 0, path}) for the first violation, if any.
  void require_valid(const nlohmann::json& instance, const std::string& file) const;

 private:
  struct Compiled;
  std::shared_ptr<const Compiled> compiled_;  // immutable, so copies share it
};

}  // namespace foonkb
