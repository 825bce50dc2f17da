#include "planner/task/motion_library.h"

#include <cstdlib>
#include <iterator>

#include "planner/task/json_input.h"
#include "src/model/error.h"
#include "src/model/identity.h"

namespace foonkb::task {
namespace {

using nlohmann::json;

constexpr std::string_view kKindNames[kEntityKinds] = {"hand", "region", "ingredient", "container", "tool", "machine"};
constexpr KindMask kObjectKinds = kind_bit(EntityKind::Ingredient) | kind_bit(EntityKind::Container) |
                                  kind_bit(EntityKind::Tool) | kind_bit(EntityKind::Machine);

// Built-in attributes and who may carry them.
struct BuiltIn {
  std::string_view name;
  KindMask carriers;
  bool writable;
  std::string_view why_not_writable;
};
constexpr BuiltIn kBuiltIns[] = {
    {"place", kObjectKinds, true, ""},
    {"holding", kind_bit(EntityKind::Hand), false, "is derived from place; set the place of the object instead"},
    {"contents", kObjectKinds, false, "is derived from place; set the place of the objects instead"},
    {"type", kObjectKinds, false, "is fixed by the environment"},
    {"use", kObjectKinds, false, "is fixed by the environment"},
    {"reaches", kind_bit(EntityKind::Hand), false, "is fixed by the environment"},
};

constexpr std::string_view kManipulationNames[] = {"grasp", "release", "pour", "cut", "stir", "press"};

ManipulationKind parse_manipulation_kind(const std::string& name, const std::string& file, const std::string& path) {
  for (size_t kind = 0; kind < std::size(kManipulationNames); ++kind)
    if (kManipulationNames[kind] == name) return static_cast<ManipulationKind>(kind);
  std::string known;
  for (std::string_view kind : kManipulationNames) known += (known.empty() ? "" : ", ") + std::string(kind);
  fail(file, path, "unknown manipulation kind '" + name + "' (known: " + known + ")");
}

const BuiltIn* find_built_in(std::string_view name) {
  for (const BuiltIn& built_in : kBuiltIns)
    if (built_in.name == name) return &built_in;
  return nullptr;
}

KindMask parse_kind(const std::string& name, const std::string& file, const std::string& path) {
  if (name == "object") return kObjectKinds;
  for (int kind = 0; kind < kEntityKinds; ++kind)
    if (kKindNames[kind] == name) return kind_bit(static_cast<EntityKind>(kind));
  fail(file, path, "unknown variable type '" + name + "'");
}

struct MotionParser {
  const MotionLibrary& library;
  const std::string& file;
  Motion& motion;

  Operand operand(const std::string& text, const std::string& path) const {
    if (text.starts_with("?")) {
      int index = motion.variable_index(text);
      if (index < 0) fail(file, path, "unknown variable " + text + " in motion " + motion.name);
      return Operand{index, ""};
    }
    return Operand{-1, text};
  }

  // Is `value` a possible value of `attribute`? Places and uses are names from the kitchen.
  void check_literal(const std::string& attribute, const Operand& value, const std::string& path) const {
    if (value.variable >= 0) {
      if (attribute != "place" && attribute != "holding" && attribute != "contents" && attribute != "reaches")
        fail(file, path, "attribute " + attribute + " cannot be compared with a variable");
      // A hand reaches the region a thing stands in; a hand stands in none.
      if (attribute == "reaches" && (motion.variables[value.variable].kinds & kind_bit(EntityKind::Hand)) != 0)
        fail(file, path, motion.variables[value.variable].name + " may be bound to a hand, which stands in no region");
      return;
    }
    if (value.literal == "empty") {
      if (attribute != "holding" && attribute != "contents")
        fail(file, path, "\"empty\" applies to holding and contents only, not to " + attribute);
      return;
    }
    if (attribute == "type") {
      if (value.literal == "hand" || value.literal == "region" || parse_kind(value.literal, file, path) == kObjectKinds)
        fail(file, path, "type must be ingredient, container, tool or machine");
      return;
    }
    if (const AttributeSpec* spec = library.find_attribute(attribute)) {
      for (const std::string& allowed : spec->values)
        if (allowed == value.literal) return;
      fail(file, path, "'" + value.literal + "' is not a value of " + attribute);
    }
  }

  void attribute_known(const std::string& attribute, int variable, const std::string& path) const {
    const KindMask kinds = motion.variables[variable].kinds;
    if (const BuiltIn* built_in = find_built_in(attribute)) {
      if ((kinds & ~built_in->carriers) != 0)
        fail(file, path, motion.variables[variable].name + " may be bound to things that have no " + attribute);
      return;
    }
    if (!library.find_attribute(attribute))
      fail(file, path, "attribute '" + attribute + "' is not declared (built-ins: place, holding, contents, type, use, reaches)");
    if ((kinds & ~kObjectKinds) != 0)
      fail(file, path, motion.variables[variable].name + " may be bound to hands or regions, which have no " + attribute);
  }

  void parse_inputs(const json& inputs, const std::string& base) {
    for (size_t i = 0; i < inputs.size(); ++i) {
      const std::string node_path = json_path(base, i);
      Operand node = operand(inputs[i]["node"].get<std::string>(), json_path(node_path, "node"));
      if (node.variable < 0) fail(file, json_path(node_path, "node"), "a node must be a variable");
      for (const auto& [attribute, value] : inputs[i]["require"].items()) {
        const std::string path = json_path(json_path(node_path, "require"), attribute);
        attribute_known(attribute, node.variable, path);
        Condition condition{node.variable, attribute, ConditionOp::Equals, {}, path};
        if (value.is_string()) {
          condition.operands.push_back(operand(value.get<std::string>(), path));
        } else if (value.contains("not")) {
          condition.op = ConditionOp::NotEquals;
          condition.operands.push_back(operand(value["not"].get<std::string>(), json_path(path, "not")));
        } else if (value.contains("one_of")) {
          condition.op = ConditionOp::OneOf;
          for (const json& item : value["one_of"]) condition.operands.push_back(operand(item.get<std::string>(), path));
        } else {
          condition.op = ConditionOp::Includes;
          if (attribute != "contents") fail(file, path, "\"includes\" applies to contents only");
          condition.operands.push_back(operand(value["includes"].get<std::string>(), json_path(path, "includes")));
        }
        for (const Operand& item : condition.operands) {
          if (condition.op == ConditionOp::Includes) {
            if (item.variable < 0) fail(file, path, "\"includes\" takes a variable");
            continue;
          }
          if (attribute == "reaches" && (condition.op != ConditionOp::Equals || item.literal == "empty"))
            fail(file, path, "reaches takes one ?variable or one region, object or machine name");
          if (attribute == "contents" && !(item.variable < 0 && item.literal == "empty"))
            fail(file, path, "contents can be compared with \"empty\" only (use {\"includes\": ?x})");
          check_literal(attribute, item, path);
        }
        motion.conditions.push_back(std::move(condition));
      }
    }
  }

  // The variable playing `role`, which must be bound to things of `allowed` kinds only.
  int role(const json& manipulation, const char* name, KindMask allowed, const std::string& base) const {
    const std::string path = json_path(base, name);
    Operand variable = operand(manipulation[name].get<std::string>(), path);
    if (variable.variable < 0) fail(file, path, std::string("the ") + name + " of a manipulation must be a variable");
    if ((motion.variables[variable.variable].kinds & ~allowed) != 0)
      fail(file, path, motion.variables[variable.variable].name + " may be bound to things that cannot be the " + name +
                           " of a manipulation");
    return variable.variable;
  }

  void parse_manipulation(const json& manipulation, const std::string& base) {
    Manipulation& parsed = motion.manipulation;
    parsed.kind = parse_manipulation_kind(manipulation["kind"].get<std::string>(), file, json_path(base, "kind"));
    parsed.hand = role(manipulation, "hand", kind_bit(EntityKind::Hand), base);
    parsed.object = role(manipulation, "object", kObjectKinds, base);
    const bool has_location = manipulation.contains("location");
    if (has_location != takes_location(parsed.kind))
      fail(file, json_path(base, has_location ? "location" : "kind"),
           "a " + std::string(manipulation_name(parsed.kind)) + " manipulation " +
               (has_location ? "takes no location" : "needs a location"));
    if (has_location) parsed.location = role(manipulation, "location", kObjectKinds | kind_bit(EntityKind::Region), base);
  }

  void parse_outputs(const json& outputs, const std::string& base) {
    for (size_t i = 0; i < outputs.size(); ++i) {
      const std::string node_path = json_path(base, i);
      const bool on_contents = outputs[i].contains("contents_of");
      const std::string key = on_contents ? "contents_of" : "node";
      Operand node = operand(outputs[i][key].get<std::string>(), json_path(node_path, key));
      if (node.variable < 0) fail(file, json_path(node_path, key), "a node must be a variable");
      for (const auto& [attribute, value] : outputs[i]["set"].items()) {
        const std::string path = json_path(json_path(node_path, "set"), attribute);
        if (!find_built_in(attribute) && !library.find_attribute(attribute))
          fail(file, path, "effect on attribute '" + attribute + "', which nobody declares");
        if (!on_contents) attribute_known(attribute, node.variable, path);
        if (const BuiltIn* built_in = find_built_in(attribute); built_in && !built_in->writable)
          fail(file, path, "an effect cannot set " + attribute + ": it " + std::string(built_in->why_not_writable));
        Operand operand_value = operand(value.get<std::string>(), path);
        if (operand_value.literal == "empty") fail(file, path, "an effect cannot set \"empty\"");
        check_literal(attribute, operand_value, path);
        motion.effects.push_back(Effect{node.variable, on_contents, attribute, operand_value, path});
      }
    }
  }
};

}  // namespace

std::string_view kind_name(EntityKind kind) { return kKindNames[static_cast<int>(kind)]; }

std::string_view manipulation_name(ManipulationKind kind) { return kManipulationNames[static_cast<int>(kind)]; }

bool takes_location(ManipulationKind kind) { return kind != ManipulationKind::Stir && kind != ManipulationKind::Press; }

int Motion::variable_index(std::string_view name) const {
  if (name.starts_with("?")) name.remove_prefix(1);
  for (size_t i = 0; i < variables.size(); ++i)
    if (std::string_view(variables[i].name).substr(1) == name) return static_cast<int>(i);
  return -1;
}

MotionLibrary MotionLibrary::load(const std::filesystem::path& file) {
  return parse(read_json_file(file, "motion library"), file.string());
}

MotionLibrary MotionLibrary::parse(const json& document, const std::string& file) {
  check_schema(document, schemas::motion_library, file);
  MotionLibrary library;
  library.file_ = file;
  if (document.contains("attributes")) {
    const json& attributes = document["attributes"];
    for (size_t i = 0; i < attributes.size(); ++i) {
      const std::string path = json_path(json_path("/attributes", i), "name");
      AttributeSpec spec{attributes[i]["name"].get<std::string>(),
                         attributes[i]["values"].get<std::vector<std::string>>(),
                         attributes[i].value("description", "")};
      if (find_built_in(spec.name)) fail(file, path, "'" + spec.name + "' is a built-in attribute");
      if (spec.name == "object" || spec.name == "name" || spec.name == "geometry" || spec.name == "position")
        fail(file, path, "'" + spec.name + "' is a reserved field name");
      if (library.find_attribute(spec.name)) fail(file, path, "duplicate attribute '" + spec.name + "'");
      library.attributes_.push_back(std::move(spec));
    }
  }
  const json& motions = document["motions"];
  for (size_t i = 0; i < motions.size(); ++i) {
    const std::string base = json_path("/motions", i);
    const json& entry = motions[i];
    Motion motion{entry["name"].get<std::string>(), entry.value("description", ""), {}, {}, {}, {}};
    if (int first = library.motion_index(motion.name); first >= 0)
      fail(file, json_path(base, "name"),
           "duplicate motion '" + motion.name + "' (first defined at /motions/" + std::to_string(first) + ")");
    const json& variables = entry["variables"];
    for (size_t v = 0; v < variables.size(); ++v) {
      const std::string path = json_path(json_path(base, "variables"), v);
      Variable variable{variables[v]["name"].get<std::string>(), 0, variables[v].value("description", "")};
      if (motion.variable_index(variable.name) >= 0)
        fail(file, json_path(path, "name"), "duplicate variable " + variable.name + " in motion " + motion.name);
      if (variable.name == "?motion" || variable.name == "?scene")
        fail(file, json_path(path, "name"), variable.name + " is reserved: plan steps use that key");
      const json& type = variables[v]["type"];
      for (const json& kind : type.is_array() ? type : json::array({type}))
        variable.kinds |= parse_kind(kind.get<std::string>(), file, json_path(path, "type"));
      motion.variables.push_back(std::move(variable));
    }
    MotionParser parser{library, file, motion};
    parser.parse_inputs(entry["inputs"], json_path(base, "inputs"));
    parser.parse_outputs(entry["outputs"], json_path(base, "outputs"));
    parser.parse_manipulation(entry["manipulation"], json_path(base, "manipulation"));
    library.motions_.push_back(std::move(motion));
  }
  return library;
}

void MotionLibrary::check_value(const std::string& attribute, const std::string& value, const std::string& file,
                                const std::string& path) const {
  const AttributeSpec* spec = find_attribute(attribute);
  if (!spec) fail(file, path, "attribute '" + attribute + "' is not declared by the motion library " + file_);
  for (const std::string& allowed : spec->values)
    if (allowed == value) return;
  fail(file, path, "'" + value + "' is not a value of " + attribute);
}

int MotionLibrary::motion_index(std::string_view name) const {
  const std::string wanted = normalize_label(name);
  for (size_t i = 0; i < motions_.size(); ++i)
    if (normalize_label(motions_[i].name) == wanted) return static_cast<int>(i);
  return -1;
}

const Motion* MotionLibrary::find_motion(std::string_view name) const {
  int index = motion_index(name);
  return index < 0 ? nullptr : &motions_[index];
}

bool MotionLibrary::sets_value(std::string_view attribute, std::string_view value) const {
  for (const Motion& motion : motions_)
    for (const Effect& effect : motion.effects)
      if (effect.attribute == attribute && effect.value.variable < 0 && effect.value.literal == value) return true;
  return false;
}

const AttributeSpec* MotionLibrary::find_attribute(std::string_view name) const {
  for (const AttributeSpec& spec : attributes_)
    if (spec.name == name) return &spec;
  return nullptr;
}

std::filesystem::path default_motion_library_path() {
  if (const char* path = std::getenv("FOONKB_MOTION_LIBRARY"); path && *path) return path;
  if (const char* data = std::getenv("FOONKB_DATA_DIR"); data && *data)
    return std::filesystem::path(data) / "motion_library.json";
  return std::filesystem::path(FOONKB_DATA_DIR_DEFAULT) / "motion_library.json";
}

}  // namespace foonkb::task
