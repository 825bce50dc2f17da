#include "src/store/universe_snapshot.h"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace foonkb {
namespace {

constexpr std::string_view kMagic = "foonkb-universe-1";

class Writer {
 public:
  void number(uint64_t value) {
    while (value >= 0x80) {
      body_ += static_cast<char>((value & 0x7f) | 0x80);
      value >>= 7;
    }
    body_ += static_cast<char>(value);
  }
  void foon_id(int id) { number(static_cast<uint64_t>(static_cast<int64_t>(id) + 1)); }
  void text(const std::string& value) {
    auto [found, added] = string_index_.try_emplace(value, strings_.size());
    if (added) strings_.push_back(&found->first);
    number(found->second);
  }
  // The magic, the string list, then the body.
  std::string finish() {
    Writer head;
    head.number(strings_.size());
    for (const std::string* value : strings_) {
      head.number(value->size());
      head.body_ += *value;
    }
    std::string out(kMagic);
    out.reserve(kMagic.size() + head.body_.size() + body_.size());
    return out.append(head.body_).append(body_);
  }

 private:
  std::string body_;
  std::unordered_map<std::string, size_t> string_index_;
  std::vector<const std::string*> strings_;  // by index; the keys of string_index_ do not move
};

// Every read is checked against the end; a failed check stops the decoding (ok() false).
class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  bool ok() const { return ok_; }

  uint64_t number() {
    uint64_t value = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      if (at_ >= in_.size()) return fail();
      const auto byte = static_cast<uint8_t>(in_[at_++]);
      value |= static_cast<uint64_t>(byte & 0x7f) << shift;
      if (!(byte & 0x80)) return value;
    }
    return fail();
  }
  // A count of items that take at least one byte each: never more than the bytes left.
  size_t count() {
    const uint64_t value = number();
    return value <= in_.size() - at_ ? static_cast<size_t>(value) : fail();
  }
  size_t index(size_t size) {
    const uint64_t value = number();
    return value < size ? static_cast<size_t>(value) : fail();
  }
  int foon_id() {
    const uint64_t value = number();
    return value <= static_cast<uint64_t>(INT32_MAX) ? static_cast<int>(value) - 1 : static_cast<int>(fail());
  }
  std::string_view bytes(size_t size) {
    if (size > in_.size() - at_) return fail(), std::string_view();
    const std::string_view value = in_.substr(at_, size);
    at_ += size;
    return value;
  }
  void read_strings() {
    strings_.resize(count());
    for (std::string_view& value : strings_) value = bytes(count());
  }
  std::string text() {
    const size_t at = index(strings_.size());
    return ok_ ? std::string(strings_[at]) : std::string();
  }
  bool at_end() const { return at_ == in_.size(); }

 private:
  // Marks the input bad and returns 0, which every caller can use until it checks ok().
  uint64_t fail() {
    ok_ = false;
    at_ = in_.size();
    return 0;
  }

  std::string_view in_;
  size_t at_ = 0;
  bool ok_ = true;
  std::vector<std::string_view> strings_;
};

void write_side(Writer& out, const std::vector<UnitEdge>& side) {
  out.number(side.size());
  for (const UnitEdge& edge : side) out.number(edge.object * 2 + (edge.in_motion ? 1 : 0));
}

std::vector<UnitEdge> read_side(Reader& in, size_t objects) {
  std::vector<UnitEdge> side(in.count());
  for (UnitEdge& edge : side) {
    const size_t value = in.index(objects * 2);
    edge = UnitEdge{value / 2, value % 2 != 0};
  }
  return side;
}

}  // namespace

std::string encode_universe(const Universe& universe) {
  Writer out;
  out.number(universe.objects.size());
  for (size_t i = 0; i < universe.objects.size(); ++i) {
    const ObjectNode& node = universe.objects[i];
    out.number(static_cast<uint64_t>(universe.object_ids[i]));
    out.text(node.label);
    out.foon_id(node.foon_id);
    out.number(node.states.size());
    for (const State& state : node.states) {
      out.text(state.label);
      out.foon_id(state.foon_id);
      out.text(state.related);
      out.number(state.ingredients.size());
      for (const std::string& ingredient : state.ingredients) out.text(ingredient);
    }
  }
  out.number(universe.units.size());
  for (const UniverseUnit& unit : universe.units) {
    out.number(static_cast<uint64_t>(unit.id));
    out.text(unit.motion);
    out.foon_id(unit.motion_foon_id);
    write_side(out, unit.inputs);
    write_side(out, unit.outputs);
  }
  out.number(universe.recipes.size());
  for (const UniverseRecipe& recipe : universe.recipes) {
    out.number(static_cast<uint64_t>(recipe.id));
    out.text(recipe.kind);
    out.text(recipe.name);
    out.number(recipe.units.size());
    for (size_t unit : recipe.units) out.number(unit);
    out.number(recipe.goals.size());
    for (const RecipeGoal& goal : recipe.goals) {
      out.number(goal.object);
      out.text(goal.category_tag);
    }
  }
  return out.finish();
}

std::optional<Universe> decode_universe(std::string_view encoded) {
  if (!encoded.starts_with(kMagic)) return std::nullopt;
  Reader in(encoded.substr(kMagic.size()));
  in.read_strings();
  Universe universe;
  const size_t objects = in.count();
  universe.object_ids.reserve(objects);
  universe.objects.resize(objects);
  for (ObjectNode& node : universe.objects) {
    universe.object_ids.push_back(static_cast<int64_t>(in.number()));
    node.label = in.text();
    node.foon_id = in.foon_id();
    node.states.resize(in.count());
    for (State& state : node.states) {
      state.label = in.text();
      state.foon_id = in.foon_id();
      state.related = in.text();
      state.ingredients.resize(in.count());
      for (std::string& ingredient : state.ingredients) ingredient = in.text();
    }
    if (!in.ok()) return std::nullopt;
  }
  universe.units.resize(in.count());
  for (UniverseUnit& unit : universe.units) {
    unit.id = static_cast<int64_t>(in.number());
    unit.motion = in.text();
    unit.motion_foon_id = in.foon_id();
    unit.inputs = read_side(in, objects);
    unit.outputs = read_side(in, objects);
    if (!in.ok()) return std::nullopt;
  }
  universe.recipes.resize(in.count());
  for (UniverseRecipe& recipe : universe.recipes) {
    recipe.id = static_cast<int64_t>(in.number());
    recipe.kind = in.text();
    recipe.name = in.text();
    recipe.units.resize(in.count());
    for (size_t& unit : recipe.units) unit = in.index(universe.units.size());
    recipe.goals.resize(in.count());
    for (RecipeGoal& goal : recipe.goals) {
      goal.object = in.index(objects);
      goal.category_tag = in.text();
    }
    if (!in.ok()) return std::nullopt;
  }
  if (!in.ok() || !in.at_end()) return std::nullopt;
  return universe;
}

}  // namespace foonkb
