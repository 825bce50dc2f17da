// Relaxation: per targeted object, the graph of its own (place, declared values) nodes under every
// motion, with the conditions on other things' state dropped and those the environment fixes kept
// (type and use, a hand's reach of a region). A shortest way in it is a lower bound on the actions
// that change the object; ObjectGoal holds those distances, split by the kinds of action counted.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "planner/task/offline/library_premises.h"
#include "planner/task/world.h"

namespace foonkb::task::offline {

inline constexpr uint8_t kFar = 255;  // an unreachable distance

// An edge of an object's graph, stored at the node it leads into.
struct Edge {
  // Shared: by a motion that may change other things too, Pour: one that moves everything in the
  // object's container; the others change the object alone, and Pick puts it into a hand, Put
  // takes it out of one, Change does neither.
  enum Kind : uint8_t { Shared, Pour, Pick, Put, Change };
  uint16_t from = 0;  // abstract node
  Kind kind = Shared;
};

// One object's lower bounds on its way to a set of goal nodes, per abstract node (kFar: unreachable).
struct ObjectGoal {
  size_t object = 0;  // object index
  // All actions changing the object; those of exclusive motions, which change it and nothing else
  // (Pick, Place, Cut); of those, the ones putting it into a hand (Pick) and the ones neither
  // putting it into nor taking it out of a hand (Cut); those of shared motions, which may change
  // several things (Pour, Mix, Cook); the shared ones that move nothing (stirs: Mix, Cook); and the
  // pours out of containers that are no goal objects of the same goals (each needs its container
  // picked up after the object went in).
  std::vector<uint8_t> distance, exclusive, picks, changes, shared, stirs, pour_picks;
  // Bit k: every way pours the object out of pour_containers()[k] (a cut onion leaves the board
  // only so). repick_bits (chains only), bit k: that container must be picked after the last pick
  // its own way to its targets needs.
  std::vector<uint32_t> forced_pours, repick_bits;
  uint32_t pick_bits = 0;  // the pour containers that are no tools (a tool's pick counts as a missing tool)
  std::vector<std::vector<uint8_t>> without_pours;  // per pour container: distance with its pours taken away
  std::vector<bool> goal;        // the abstract nodes where the goals hold
  std::vector<bool> may_end_in;  // per entity: the place of some goal node
};

class Relaxation {
 public:
  // Projects each object onto its place and the declared attributes marked in `projected` (per
  // attribute of the library); conditions and effects on the others are dropped, which keeps
  // every distance a lower bound. Throws Error(BadInput) when the projected values are too many for
  // 16-bit nodes.
  Relaxation(const World& world, const LibraryPremises& premises, std::vector<bool> projected);

  // An abstract node: the object's place * value_combinations() + its values' mixed-radix index.
  size_t abstract_node(const WorldState& state, size_t object) const;
  size_t node_count() const { return world_->entities().size() * value_combinations_; }
  EntityId place_at(size_t node) const { return static_cast<EntityId>(node / value_combinations_); }
  uint16_t value_at(size_t node, size_t declared) const;

  // Builds the object's graph, once.
  void build_projection(size_t object);
  // Every cost to `goal`, and from there on to `later`'s goals when it is given (a chain);
  // goal_objects: per entity, is it an object of the same goals?
  ObjectGoal costs_to(size_t object, std::vector<bool> goal, std::vector<bool> may_end_in, const ObjectGoal* later,
                      const std::vector<bool>& goal_objects) const;
  // reached[n][m]: node m is reachable from node n in the object's graph.
  std::vector<std::vector<bool>> reachability(size_t object) const;
  // No motion of the object itself takes it out of its place from `node` (seasoning in the sauce
  // cup cannot be picked), so it leaves only with its container.
  bool sealed_in_place(size_t object, size_t node) const { return sealed_in_place_[object][node]; }

  // The first 32 containers, those whose pours ObjectGoal's bits track.
  const std::vector<EntityId>& pour_containers() const { return pour_containers_; }
  uint32_t pour_container_bit(EntityId entity) const { return pour_container_bit_[entity]; }

 private:
  bool fixed_conditions_hold(const CompiledMotion& motion, const std::array<EntityId, kMaxVariables>& forced) const;
  void add_motion_edges(size_t object, const CompiledMotion& motion, size_t from, const std::vector<uint16_t>& values,
                        std::vector<bool>& leaves_alone);
  void mark_sealed(size_t object, const std::vector<bool>& leaves_alone);
  // Shortest distances to the goal nodes, each goal node starting at its `initial` cost and an
  // edge costing cost(edge), 0 or 1; an edge costing kFar is not taken.
  template <typename Cost>
  std::vector<uint8_t> distances_to(size_t object, const std::vector<bool>& goal, const std::vector<uint8_t>& initial,
                                    Cost&& cost) const;

  const World* world_;
  const LibraryPremises* premises_;
  std::vector<bool> projected_;  // per declared attribute
  size_t value_combinations_ = 1;
  std::vector<size_t> value_multipliers_;  // 0 for an attribute not projected
  std::vector<EntityId> pour_containers_;
  std::vector<uint32_t> pour_container_bit_;  // per entity: its bit in forced_pours, or 0
  // Per object, per abstract node: the edges into it; empty for untargeted objects.
  std::vector<std::vector<std::vector<Edge>>> edges_into_;
  std::vector<std::vector<bool>> sealed_in_place_;  // per object, per abstract node
};

}  // namespace foonkb::task::offline
