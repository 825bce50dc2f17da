#include "src/model/json_schema.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <unordered_map>
#include <unordered_set>

#include "src/model/error.h"
#include "src/model/input_file.h"
#include "src/model/pattern.h"

namespace foonkb {

using nlohmann::json;

namespace {

// A $ref chain that never reaches an instance keyword ({"$ref": "#"}) would recurse forever.
constexpr int kMaxDepth = 256;

std::string pointer_token(const std::string& key) {
  std::string escaped;
  for (char c : key) {
    if (c == '~') escaped += "~0";
    else if (c == '/') escaped += "~1";
    else escaped += c;
  }
  return "/" + escaped;
}

std::string percent_decode(const std::string& text) {
  std::string decoded;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '%' && i + 2 < text.size() && std::isxdigit(static_cast<unsigned char>(text[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(text[i + 2]))) {
      decoded += static_cast<char>(std::stoi(text.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      decoded += text[i];
    }
  }
  return decoded;
}

std::size_t code_points(const std::string& text) {
  std::size_t count = 0;
  for (unsigned char c : text)
    if ((c & 0xC0) != 0x80) ++count;
  return count;
}

bool is_integer(const json& value) {
  if (value.is_number_integer()) return true;
  if (!value.is_number_float()) return false;
  double number = value.get<double>();
  return std::isfinite(number) && std::floor(number) == number;
}

bool has_type(const json& value, const std::string& type) {
  if (type == "integer") return is_integer(value);
  if (type == "number") return value.is_number();
  if (type == "string") return value.is_string();
  if (type == "object") return value.is_object();
  if (type == "array") return value.is_array();
  if (type == "boolean") return value.is_boolean();
  if (type == "null") return value.is_null();
  return false;
}

std::string type_name(const json& value) {
  if (is_integer(value)) return "integer";
  if (value.is_number()) return "number";
  return value.type_name();
}

// Short rendering of a value for messages.
std::string show(const json& value) {
  std::string text = value.dump();
  if (text.size() > 80) text = text.substr(0, 77) + "...";
  return text;
}

bool is_multiple(const json& value, const json& divisor) {
  if (value.is_number_integer() && divisor.is_number_integer()) {
    auto d = divisor.get<std::int64_t>();
    return d != 0 && value.get<std::int64_t>() % d == 0;
  }
  double quotient = value.get<double>() / divisor.get<double>();
  if (!std::isfinite(quotient)) return false;
  return std::fabs(quotient - std::round(quotient)) <= 1e-9 * std::max(1.0, std::fabs(quotient));
}

// What compiling leaves for checking, keyed by the address of a node inside the schema document
// (stable: the document never changes after compiling).
struct CompiledTables {
  bool ref_siblings_apply = false;
  std::unordered_map<const json*, Pattern> patterns;  // "pattern" nodes and patternProperties values
  std::unordered_map<const json*, const json*> refs;     // "$ref" node -> target schema
};

}  // namespace

struct JsonSchema::Compiled : CompiledTables {
  json root;
  std::string name;
  std::unordered_set<const json*> compiled;

  [[noreturn]] void fail(const std::string& schema_path, const std::string& message) const {
    throw Error(ErrorKind::BadInput, "invalid schema: " + message, Location{name, 0, schema_path});
  }

  Pattern compile_pattern(const std::string& pattern, const std::string& schema_path) const {
    try {
      return Pattern(pattern);
    } catch (const std::invalid_argument& error) {
      fail(schema_path, "pattern \"" + pattern + "\" is not a valid regular expression: " + error.what());
    }
  }

  const json& resolve(const std::string& reference, const std::string& schema_path) const {
    if (reference.empty() || reference[0] != '#')
      fail(schema_path, "$ref \"" + reference + "\" is not local to this document (only \"#...\" is supported)");
    std::string fragment = percent_decode(reference.substr(1));
    if (fragment.empty()) return root;
    if (fragment[0] != '/') fail(schema_path, "$ref \"" + reference + "\": anchors are not supported");
    try {
      json::json_pointer pointer(fragment);
      if (!root.contains(pointer)) fail(schema_path, "$ref \"" + reference + "\" does not resolve");
      return root.at(pointer);
    } catch (const json::exception& error) {
      fail(schema_path, "$ref \"" + reference + "\" is not a valid JSON pointer: " + error.what());
    }
  }

  void compile_each(const json& schemas, const std::string& schema_path) {
    if (!schemas.is_array()) fail(schema_path, "must be an array of schemas");
    for (std::size_t i = 0; i < schemas.size(); ++i) compile(schemas[i], schema_path + "/" + std::to_string(i));
  }

  void compile_members(const json& schemas, const std::string& schema_path) {
    if (!schemas.is_object()) fail(schema_path, "must be an object of schemas");
    for (const auto& [key, schema] : schemas.items()) compile(schema, schema_path + pointer_token(key));
  }

  // Walks every subschema once: compiles regexes, resolves $refs, rejects malformed keywords.
  void compile(const json& schema, const std::string& schema_path) {
    if (schema.is_boolean()) return;
    if (!schema.is_object()) fail(schema_path, "a schema must be an object or a boolean");
    if (!compiled.insert(&schema).second) return;
    for (const auto& [keyword, value] : schema.items()) {
      std::string here = schema_path + pointer_token(keyword);
      if (keyword == "$ref") {
        if (!value.is_string()) fail(here, "$ref must be a string");
        const json& target = resolve(value.get<std::string>(), here);
        refs[&value] = &target;
        compile(target, value.get<std::string>().substr(1));
      } else if (keyword == "pattern") {
        if (!value.is_string()) fail(here, "pattern must be a string");
        patterns.emplace(&value, compile_pattern(value.get<std::string>(), here));
      } else if (keyword == "patternProperties") {
        compile_members(value, here);
        for (const auto& [pattern, subschema] : value.items())
          patterns.emplace(&subschema, compile_pattern(pattern, here + pointer_token(pattern)));
      } else if (keyword == "properties" || keyword == "definitions" || keyword == "$defs" ||
                 keyword == "dependentSchemas") {
        compile_members(value, here);
      } else if (keyword == "dependencies") {
        if (!value.is_object()) fail(here, "dependencies must be an object");
        for (const auto& [key, dependency] : value.items())
          if (!dependency.is_array()) compile(dependency, here + pointer_token(key));
      } else if (keyword == "items") {
        if (value.is_array()) compile_each(value, here);
        else compile(value, here);
      } else if (keyword == "prefixItems" || keyword == "allOf" || keyword == "anyOf" || keyword == "oneOf") {
        compile_each(value, here);
      } else if (keyword == "additionalItems" || keyword == "additionalProperties" || keyword == "contains" ||
                 keyword == "propertyNames" || keyword == "not" || keyword == "if" || keyword == "then" ||
                 keyword == "else") {
        compile(value, here);
      } else if (keyword == "type") {
        auto known = [](const json& type) {
          return type.is_string() && (type == "integer" || type == "number" || type == "string" ||
                                      type == "object" || type == "array" || type == "boolean" || type == "null");
        };
        bool ok = value.is_array() ? std::all_of(value.begin(), value.end(), known) : known(value);
        if (!ok) fail(here, "unknown type " + show(value));
      } else if (keyword == "required" || keyword == "enum") {
        if (!value.is_array()) fail(here, keyword + " must be an array");
      } else if (keyword == "minimum" || keyword == "maximum" || keyword == "exclusiveMinimum" ||
                 keyword == "exclusiveMaximum" || keyword == "multipleOf" || keyword == "minLength" ||
                 keyword == "maxLength" || keyword == "minItems" || keyword == "maxItems" ||
                 keyword == "minProperties" || keyword == "maxProperties") {
        if (!value.is_number()) fail(here, keyword + " must be a number");
      }
    }
  }
};

namespace {

class Checker {
 public:
  explicit Checker(const CompiledTables& compiled) : compiled_(compiled) {}

  void check(const json& schema, const json& value, const std::string& path, std::vector<SchemaViolation>& out,
             int depth) const;

 private:
  bool valid(const json& schema, const json& value, int depth) const {
    std::vector<SchemaViolation> ignored;
    check(schema, value, "", ignored, depth + 1);
    return ignored.empty();
  }
  void check_object(const json& schema, const json& value, const std::string& path,
                    std::vector<SchemaViolation>& out, int depth) const;
  void check_array(const json& schema, const json& value, const std::string& path,
                   std::vector<SchemaViolation>& out, int depth) const;
  void check_scalar(const json& schema, const json& value, const std::string& path,
                    std::vector<SchemaViolation>& out) const;
  void check_combinators(const json& schema, const json& value, const std::string& path,
                         std::vector<SchemaViolation>& out, int depth) const;

  const CompiledTables& compiled_;
};

void Checker::check(const json& schema, const json& value, const std::string& path,
                    std::vector<SchemaViolation>& out, int depth) const {
  if (depth > kMaxDepth) {
    out.push_back({path, "schema $ref recursion does not terminate"});
    return;
  }
  if (schema.is_boolean()) {
    if (!schema.get<bool>()) out.push_back({path, "no value is allowed here"});
    return;
  }
  if (auto reference = schema.find("$ref"); reference != schema.end()) {
    check(*compiled_.refs.at(&*reference), value, path, out, depth + 1);
    if (!compiled_.ref_siblings_apply) return;
  }
  if (auto type = schema.find("type"); type != schema.end()) {
    bool matches = type->is_array()
                       ? std::any_of(type->begin(), type->end(), [&](const json& t) { return has_type(value, t); })
                       : has_type(value, type->get<std::string>());
    if (!matches) {
      out.push_back({path, "expected " + (type->is_array() ? "one of " + show(*type) : type->get<std::string>()) +
                               ", got " + type_name(value)});
      return;  // the other keywords would only repeat the type mismatch
    }
  }
  if (auto allowed = schema.find("enum"); allowed != schema.end()) {
    if (std::find(allowed->begin(), allowed->end(), value) == allowed->end())
      out.push_back({path, show(value) + " is not one of " + show(*allowed)});
  }
  if (auto constant = schema.find("const"); constant != schema.end() && *constant != value)
    out.push_back({path, "must be " + show(*constant) + ", got " + show(value)});
  if (value.is_object()) check_object(schema, value, path, out, depth);
  if (value.is_array()) check_array(schema, value, path, out, depth);
  check_scalar(schema, value, path, out);
  check_combinators(schema, value, path, out, depth);
}

void Checker::check_object(const json& schema, const json& value, const std::string& path,
                           std::vector<SchemaViolation>& out, int depth) const {
  if (auto required = schema.find("required"); required != schema.end()) {
    for (const json& name : *required)
      if (name.is_string() && !value.contains(name.get<std::string>()))
        out.push_back({path + pointer_token(name.get<std::string>()), "required property is missing"});
  }
  auto properties = schema.find("properties");
  auto pattern_properties = schema.find("patternProperties");
  auto additional = schema.find("additionalProperties");
  auto names = schema.find("propertyNames");
  for (const auto& [key, member] : value.items()) {
    std::string here = path + pointer_token(key);
    bool described = false;
    if (properties != schema.end()) {
      if (auto property = properties->find(key); property != properties->end()) {
        described = true;
        check(*property, member, here, out, depth + 1);
      }
    }
    if (pattern_properties != schema.end()) {
      for (const auto& [pattern, subschema] : pattern_properties->items()) {
        if (compiled_.patterns.at(&subschema).search(key)) {
          described = true;
          check(subschema, member, here, out, depth + 1);
        }
      }
    }
    if (!described && additional != schema.end()) {
      if (additional->is_boolean() && !additional->get<bool>())
        out.push_back({here, "property \"" + key + "\" is not allowed"});
      else
        check(*additional, member, here, out, depth + 1);
    }
    if (names != schema.end() && !valid(*names, json(key), depth))
      out.push_back({here, "property name \"" + key + "\" does not match propertyNames"});
  }
  auto check_dependency = [&](const std::string& key, const json& dependency) {
    if (!value.contains(key)) return;
    if (dependency.is_array()) {
      for (const json& name : dependency)
        if (name.is_string() && !value.contains(name.get<std::string>()))
          out.push_back({path + pointer_token(name.get<std::string>()),
                         "required property is missing (because \"" + key + "\" is present)"});
    } else {
      check(dependency, value, path, out, depth + 1);
    }
  };
  for (const char* keyword : {"dependencies", "dependentRequired", "dependentSchemas"})
    if (auto dependencies = schema.find(keyword); dependencies != schema.end())
      for (const auto& [key, dependency] : dependencies->items()) check_dependency(key, dependency);
  if (auto minimum = schema.find("minProperties"); minimum != schema.end() && value.size() < minimum->get<double>())
    out.push_back({path, "must have at least " + minimum->dump() + " properties, has " + std::to_string(value.size())});
  if (auto maximum = schema.find("maxProperties"); maximum != schema.end() && value.size() > maximum->get<double>())
    out.push_back({path, "must have at most " + maximum->dump() + " properties, has " + std::to_string(value.size())});
}

void Checker::check_array(const json& schema, const json& value, const std::string& path,
                          std::vector<SchemaViolation>& out, int depth) const {
  // Positional schemas: prefixItems (2020-12, then "items" for the rest) or an array "items"
  // (draft-07, then "additionalItems" for the rest).
  const json* positional = nullptr;
  const json* rest = nullptr;
  auto items = schema.find("items");
  if (auto prefix = schema.find("prefixItems"); prefix != schema.end()) {
    positional = &*prefix;
    if (items != schema.end()) rest = &*items;
  } else if (items != schema.end() && items->is_array()) {
    positional = &*items;
    if (auto additional = schema.find("additionalItems"); additional != schema.end()) rest = &*additional;
  } else if (items != schema.end()) {
    rest = &*items;
  }
  for (std::size_t i = 0; i < value.size(); ++i) {
    std::string here = path + "/" + std::to_string(i);
    if (positional && i < positional->size()) check((*positional)[i], value[i], here, out, depth + 1);
    else if (rest && rest->is_boolean() && !rest->get<bool>())
      out.push_back({here, "no item is allowed at index " + std::to_string(i)});
    else if (rest) check(*rest, value[i], here, out, depth + 1);
  }
  if (auto contains = schema.find("contains"); contains != schema.end()) {
    if (std::none_of(value.begin(), value.end(), [&](const json& item) { return valid(*contains, item, depth); }))
      out.push_back({path, "no item matches the schema in \"contains\""});
  }
  if (auto minimum = schema.find("minItems"); minimum != schema.end() && value.size() < minimum->get<double>())
    out.push_back({path, "must have at least " + minimum->dump() + " items, has " + std::to_string(value.size())});
  if (auto maximum = schema.find("maxItems"); maximum != schema.end() && value.size() > maximum->get<double>())
    out.push_back({path, "must have at most " + maximum->dump() + " items, has " + std::to_string(value.size())});
  if (auto unique = schema.find("uniqueItems"); unique != schema.end() && unique->is_boolean() && unique->get<bool>()) {
    for (std::size_t i = 0; i < value.size(); ++i)
      for (std::size_t j = i + 1; j < value.size(); ++j)
        if (value[i] == value[j]) {
          out.push_back({path + "/" + std::to_string(j), "duplicates item " + std::to_string(i)});
          return;
        }
  }
}

void Checker::check_scalar(const json& schema, const json& value, const std::string& path,
                           std::vector<SchemaViolation>& out) const {
  if (value.is_number()) {
    double number = value.get<double>();
    auto bound = [&](const char* keyword, auto broken, const char* relation) {
      if (auto limit = schema.find(keyword); limit != schema.end() && broken(number, limit->get<double>()))
        out.push_back({path, show(value) + " must be " + relation + " " + limit->dump()});
    };
    bound("minimum", std::less<double>(), ">=");
    bound("maximum", std::greater<double>(), "<=");
    bound("exclusiveMinimum", std::less_equal<double>(), ">");
    bound("exclusiveMaximum", std::greater_equal<double>(), "<");
    if (auto divisor = schema.find("multipleOf"); divisor != schema.end() && !is_multiple(value, *divisor))
      out.push_back({path, show(value) + " is not a multiple of " + divisor->dump()});
  }
  if (value.is_string()) {
    const std::string& text = value.get_ref<const std::string&>();
    std::size_t length = code_points(text);
    if (auto minimum = schema.find("minLength"); minimum != schema.end() && length < minimum->get<double>())
      out.push_back({path, "must be at least " + minimum->dump() + " characters long"});
    if (auto maximum = schema.find("maxLength"); maximum != schema.end() && length > maximum->get<double>())
      out.push_back({path, "must be at most " + maximum->dump() + " characters long"});
    if (auto pattern = schema.find("pattern"); pattern != schema.end() &&
                                                !compiled_.patterns.at(&*pattern).search(text))
      out.push_back({path, show(value) + " does not match the pattern " + pattern->dump()});
  }
}

void Checker::check_combinators(const json& schema, const json& value, const std::string& path,
                                std::vector<SchemaViolation>& out, int depth) const {
  if (auto all = schema.find("allOf"); all != schema.end())
    for (const json& subschema : *all) check(subschema, value, path, out, depth + 1);

  // For anyOf/oneOf the closest alternative's first violation says what to fix.
  auto alternatives = [&](const json& schemas, std::vector<std::size_t>& matching) {
    std::vector<SchemaViolation> closest;
    for (std::size_t i = 0; i < schemas.size(); ++i) {
      std::vector<SchemaViolation> violations;
      check(schemas[i], value, path, violations, depth + 1);
      if (violations.empty()) matching.push_back(i);
      else if (closest.empty() || violations.size() < closest.size()) closest = std::move(violations);
    }
    return closest;
  };
  auto none_matched = [&](const char* keyword, std::size_t count, const std::vector<SchemaViolation>& closest) {
    std::string message = std::string("matches none of the ") + std::to_string(count) + " alternatives in " + keyword;
    if (!closest.empty()) {
      const SchemaViolation& first = closest.front();
      message += " (closest: " + (first.path.empty() ? std::string() : first.path + ": ") + first.message + ")";
    }
    out.push_back({path, message});
  };
  if (auto any = schema.find("anyOf"); any != schema.end()) {
    std::vector<std::size_t> matching;
    auto closest = alternatives(*any, matching);
    if (matching.empty()) none_matched("anyOf", any->size(), closest);
  }
  if (auto one = schema.find("oneOf"); one != schema.end()) {
    std::vector<std::size_t> matching;
    auto closest = alternatives(*one, matching);
    if (matching.empty()) none_matched("oneOf", one->size(), closest);
    else if (matching.size() > 1)
      out.push_back({path, "matches alternatives " + std::to_string(matching[0]) + " and " +
                               std::to_string(matching[1]) + " of oneOf; exactly one must match"});
  }
  if (auto negated = schema.find("not"); negated != schema.end() && valid(*negated, value, depth))
    out.push_back({path, "must not match the schema in \"not\""});
  if (auto condition = schema.find("if"); condition != schema.end()) {
    const char* branch = valid(*condition, value, depth) ? "then" : "else";
    if (auto chosen = schema.find(branch); chosen != schema.end()) check(*chosen, value, path, out, depth + 1);
  }
}

}  // namespace

JsonSchema::JsonSchema(json schema, std::string name) {
  auto compiled = std::make_shared<Compiled>();
  compiled->root = std::move(schema);
  compiled->name = std::move(name);
  if (compiled->root.is_object()) {
    std::string dialect = compiled->root.value("$schema", "");
    compiled->ref_siblings_apply =
        dialect.find("2019-09") != std::string::npos || dialect.find("2020-12") != std::string::npos;
  }
  compiled->compile(compiled->root, "");
  compiled_ = std::move(compiled);
}

JsonSchema JsonSchema::load(const std::filesystem::path& file) {
  return JsonSchema(read_json_file(file, "schema file"), file.string());
}

const JsonSchema& JsonSchema::embedded(const EmbeddedText& schema) {
  static std::mutex mutex;
  static std::map<const EmbeddedText*, JsonSchema> compiled;  // nodes stay put: references remain valid
  const std::lock_guard lock(mutex);
  auto found = compiled.find(&schema);
  if (found == compiled.end())
    found = compiled.emplace(&schema, JsonSchema(json::parse(schema.text), std::string(schema.file))).first;
  return found->second;
}

const json& JsonSchema::document() const { return compiled_->root; }

std::vector<SchemaViolation> JsonSchema::validate(const json& instance) const {
  std::vector<SchemaViolation> violations;
  Checker(*compiled_).check(compiled_->root, instance, "", violations, 0);
  return violations;
}

void JsonSchema::require_valid(const json& instance, const std::string& file) const {
  auto violations = validate(instance);
  if (violations.empty()) return;
  std::string message = violations.front().message;
  if (violations.size() > 1) message += " (and " + std::to_string(violations.size() - 1) + " more)";
  std::string path = violations.front().path.empty() ? "(document)" : violations.front().path;
  throw Error(ErrorKind::BadInput, message, Location{file, 0, path});
}

}  // namespace foonkb
