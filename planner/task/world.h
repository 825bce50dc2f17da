// World: the motion library and an environment compiled to integers so that checking a step is a
// few array reads. Every name is interned once: entities (hands, regions, objects) get ids, attribute
// values get indices. A kitchen WorldState is a flat vector: per object its place, then each attribute
// the library declares. An Action is a motion index and one entity per variable. Nothing on the
// check/apply path allocates or looks a name up; the planners and the validator share this.
// The library and the environment must outlive the World.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "planner/task/environment.h"
#include "planner/task/motion_library.h"

namespace foonkb::task {

using EntityId = uint16_t;
inline constexpr EntityId kNoEntity = 0xffff;
inline constexpr int kMaxVariables = 8;
inline constexpr int kMaxOperands = 8;

struct Action {
  uint16_t motion = 0;
  std::array<EntityId, kMaxVariables> binding{};
  bool operator==(const Action&) const = default;
};

// The whole kitchen at one moment (the core's State is one object's state).
struct WorldState {
  std::vector<uint16_t> values;
  bool operator==(const WorldState&) const = default;
};

struct Entity {
  std::string name;  // as the environment spells it
  EntityKind kind = EntityKind::Region;
  uint16_t use = 0;  // interned "use" of an object, 0 = none
  PhysicalForm form = PhysicalForm::Solid;  // hands and regions are solid
};

enum class AttributeCode : uint8_t { Place, Holding, Contents, Type, Use, Reaches, Declared };

struct CompiledOperand {
  int8_t variable = -1;   // or a literal:
  uint16_t literal = 0;   // entity id (kNoEntity = "empty"), kind, use id or value index
};

struct CompiledCondition {
  uint8_t variable = 0;
  AttributeCode attribute = AttributeCode::Place;
  uint8_t declared = 0;  // index into MotionLibrary::attributes() when Declared
  ConditionOp op = ConditionOp::Equals;
  uint8_t operand_count = 0;
  std::array<CompiledOperand, kMaxOperands> operands{};
};

struct CompiledEffect {
  uint8_t variable = 0;
  bool on_contents = false;
  AttributeCode attribute = AttributeCode::Place;  // Place or Declared
  uint8_t declared = 0;
  CompiledOperand value;
};

struct CompiledMotion {
  uint8_t variable_count = 0;
  std::array<KindMask, kMaxVariables> kinds{};
  std::array<std::vector<EntityId>, kMaxVariables> domains;  // entities of the right kinds, by name
  std::vector<CompiledCondition> conditions;                 // same order as Motion::conditions
  std::vector<CompiledEffect> effects;
};

class World {
 public:
  // Throws Error(BadInput) when the library names a thing (a place literal) the kitchen lacks,
  // or a motion has more than kMaxVariables variables.
  World(const MotionLibrary& library, const Environment& environment);

  const MotionLibrary& library() const { return *library_; }
  const Environment& environment() const { return *environment_; }
  const std::vector<Entity>& entities() const { return entities_; }
  const std::vector<CompiledMotion>& motions() const { return motions_; }
  EntityId first_object() const { return first_object_; }
  size_t object_count() const { return entities_.size() - first_object_; }
  size_t stride() const { return stride_; }  // values per object in a WorldState
  bool is_object(EntityId id) const { return id != kNoEntity && id >= first_object_ && id < entities_.size(); }

  std::optional<EntityId> find(std::string_view name) const;  // case-insensitive
  const std::string& name(EntityId id) const;                 // "nothing" for kNoEntity
  // "; did you mean 'onion'?" when `name` is a slip of a name of the kitchen ("onoin"), else "".
  std::string suggestion(std::string_view name) const;
  const std::string& use_name(uint16_t use) const { return uses_[use]; }
  const std::string& value_name(size_t declared, uint16_t value) const;

  WorldState initial_state() const { return initial_; }
  EntityId place(const WorldState& state, EntityId object) const {
    return state.values[(object - first_object_) * stride_];
  }
  uint16_t value(const WorldState& state, EntityId object, size_t declared) const {
    return state.values[(object - first_object_) * stride_ + 1 + declared];
  }
  EntityId holding(const WorldState& state, EntityId hand) const;
  // Objects whose place is `holder`, in entity order.
  std::vector<EntityId> contents(const WorldState& state, EntityId holder) const;
  // The region a thing stands in, following places up through containers and machines; the
  // region itself for a region, kNoEntity for a hand or a thing in a hand.
  EntityId region_of(const WorldState& state, EntityId thing) const;
  // Does the environment let `hand` work in `region`? Both are entity ids.
  bool reaches(EntityId hand, EntityId region) const { return reach_[size_t(hand) * entities_.size() + region]; }
  // The object that stands on the region `thing` is in (itself, or the outermost container or machine
  // holding it); kNoEntity for a region, a hand or a thing in a hand.
  EntityId standing_object(const WorldState& state, EntityId thing) const;
  // Does `hand` reach the spot `object` stands on at the start (the environment's reached_by)? True
  // for an object without one, or once it has left the region it started on.
  bool reaches_spot(const WorldState& state, EntityId hand, EntityId object) const;

  // The built-in precondition no library states: a hand grasps only solids. The grasped object of
  // an action whose motion grasps, else kNoEntity; form_allows is false when it is not solid.
  EntityId grasped(const Action& action) const;
  bool form_allows(const Action& action) const;
  // The second one: the acting hand reaches the spots of the things its manipulation handles (the
  // object and the location roles, each the object standing on a region for it). The first such
  // object whose spot it does not reach, else kNoEntity.
  EntityId unreached_spot(const WorldState& state, const Action& action) const;
  // The third one: the environment's refusal of the action (a hand, motion, object and location the
  // motion layer found no motion for), else nullptr.
  const MotionRefusal* refusal(const Action& action) const {
    return refusals_.empty() ? nullptr : find_refusal(action);
  }
  // The fourth: no effect puts a thing inside itself (a board's contents scooped into the pan that
  // lies on it). The thing that would end up inside itself, else kNoEntity.
  EntityId enclosed_in_itself(const WorldState& state, const Action& action) const;
  // The hot path: does every condition of the action hold, the four built-in ones included?
  // (Kinds are checked by the caller.)
  bool holds(const WorldState& state, const Action& action) const;
  bool condition_holds(const WorldState& state, const Action& action, const CompiledCondition& condition) const;
  // Writes the action's effects into `after`, which must start equal to `before`.
  void apply(const WorldState& before, const Action& action, WorldState& after) const;

 private:
  const MotionLibrary* library_;
  const Environment* environment_;
  std::vector<Entity> entities_;
  std::unordered_map<std::string, EntityId> by_name_;  // normalised names; not on the hot path
  std::vector<std::string> uses_;
  EntityId first_object_ = 0;
  size_t stride_ = 1;
  WorldState initial_;
  std::vector<bool> reach_;  // hand id * entity count + region id; hands are the first entities
  std::vector<bool> spot_reach_;  // hand id * object count + object index: reached_by at the start
  std::vector<CompiledMotion> motions_;
  struct CompiledRefusal {
    uint16_t motion = 0;
    EntityId hand = kNoEntity, object = kNoEntity, location = kNoEntity;  // location kNoEntity: any
    const MotionRefusal* source = nullptr;
  };
  std::vector<CompiledRefusal> refusals_;
  const MotionRefusal* find_refusal(const Action& action) const;
};

}  // namespace foonkb::task
