// OfflinePlanner: the default task planner; deterministic, no network. It searches over the motion
// library from the start state through the targets of every relevant scene in order (a scene counts
// as reached as soon as its targets hold) and fills the steps a video omits (cutting the onion) on
// the way. Every search is A* with an admissible heuristic, the largest of three lower bounds built
// on a relaxation of the library per targeted object (conditions on other things' state dropped; a
// hand's reach of a region kept, as the environment fixes it), each object's distance to its
// targets through the scenes in order:
//   - one object's own actions, plus the tool picks and the pick of a container it can leave only
//     with (and the hand to free for them) that no object's distance counts;
//   - additive: the actions of every object that change it alone (Pick, Place, Cut: none changes
//     two objects, so they add up), the picks of tools and of containers some object must be poured
//     out of (one each; not a goal container whose own way still counts a pick, which may be the
//     same pick: the meat tray picked to go to the Workspace pours the beef out on the way, unless
//     its last target puts it down before a scene after which something must still be poured out
//     of it: the pan on the stove at scene 2, the seasoning poured out after scene 7), and the
//     shared actions (Pour, Mix, Cook), at least those of one object and at least one pour per
//     container some object must be poured out of on every way (the board under the cut onion)
//     plus the stirs: one object's, or those the targets' windows of scenes force (stir_windows:
//     the beef cooked by scene 5 and the seasoning cooked in scene 7 take two Cooks);
//   - hands: a hand holds one thing, so the puts are at least the picks less the hands empty now.
// Each bound is checked against the library at load (one thing a hand, pours from a hand, nothing
// put into a held container, a motion's effects on one thing or its contents, values that only
// stirs set) and left out where the library breaks its premise. The heuristic is
// not always consistent, so a state is opened again when a shorter way to it turns up. Ties among
// equally short ways prefer end states closer to the later targets. The same relaxation through
// the targets of ALL remaining scenes is the dead-end test: a state in which some object can no
// longer reach a later target (onion mixed with the sauce although the last scene wants it cut) is
// cut, so an early choice that makes a later scene impossible is never kept. Modes:
//   Shortest (default): the Lookahead plan, its rests shortened, then one A* over (state, scenes
//     reached) for a plan of fewer steps. Scene by scene, Lookahead cannot see that a thing it
//     puts down and picks up again, unused in between, could have stayed in hand had a later
//     scene's steps come earlier: gyudon's spatula, put back between the Cooks so that the same
//     hand can mix the seasoning. So from the step that picked such a thing (latest first; not the
//     first step, the proof's start), a joint search through the remaining scenes looks for a
//     shorter rest, the rest's length as its bound (f >= bound cut), suffix_expansions states in
//     all; a rest it finds replaces the plan's and the parked things are found again. Then the
//     proof: the joint search from the start with the plan's length as the bound and
//     proof_expansions states at most. If it finds a plan, that plan is returned; if it runs out
//     of states below the bound, the plan is the fewest actions for the whole recipe. Either way
//     proven_shortest is set. If it runs out of budget, the plan is returned with proven_shortest
//     false and fewest_possible the largest f it took from the open list: no plan is shorter.
//     Sample recipes: beef stir fry 9, onion salad 17, scrambled egg 17 and tomato salad 9 (where
//     Lookahead alone takes 12) are proven; gyudon's Lookahead 31 is shortened to 29 from the
//     spatula's first pick (1,199 states; the seasoning is mixed before the first Cook, so the
//     spatula stays in hand between the Cooks), which is not proven (no plan has fewer than 27).
//     When Lookahead gives up, the joint search decides with the budget left.
//   Lookahead: each scene's steps are the fewest from the previous scene's end state among the end
//     states that pass the dead-end test (backtracking to the scene's next end state when a later
//     scene still fails, or exceeds its share, 1 / (max_backtracks + 1), of the budget left). The
//     recipe as a whole is not proven shortest.
//   Joint: the same joint A* with no bound: the fewest actions for the whole recipe when it ends
//     within max_expansions (proven_shortest), but slow on long recipes.
//   Greedy: the baseline the paper's failure is shown with, scene by scene with no lookahead.
// Proofs hold among plans that bind only relevant things: the targets' objects and places, what
// holds them, what is in a hand, the tools and containers whose use a needed motion demands, and
// the machines of motions that set a wanted value; of the free regions (no target names them) only
// those no other free region dominates are destinations (one reached by more hands, or by the same
// hands and first by name); and among plans of at most max_depth steps. Other ties go to the
// earlier motion in the library, then to a thing's own region in the kitchen file as its
// destination (the board goes back to the Workspace), then to regions before containers, then to
// things by name. When no plan exists it says which scene's targets are unreachable and why;
// limit_reached marks a "no plan" that is not proven (the expansion budget or the backtracks ran out).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "planner/task/plan.h"
#include "planner/task/targets.h"
#include "planner/task/world.h"

namespace foonkb::task {

struct PlannerSettings {
  size_t max_expansions = 1'000'000;  // states taken from the open lists of one plan() call, in all
  size_t max_depth = 250;             // actions in a plan
  enum class Mode { Shortest, Lookahead, Joint, Greedy } mode = Mode::Shortest;
  size_t max_backtracks = 16;          // Lookahead, Shortest: other end states tried per scene
  size_t proof_expansions = 1'000;   // Shortest: states for proving the Lookahead plan shortest, at most
  size_t suffix_expansions = 2'000;  // Shortest: states for shortening the Lookahead plan's rests, in all
};

struct PlanResult {
  bool solved = false;
  Plan plan;                    // steps carry their 1-based targets scene
  std::vector<Action> actions;  // the same steps, resolved
  size_t expansions = 0, generated = 0;
  bool limit_reached = false;   // gave up at a setting, so "no plan" is not proven
  bool proven_shortest = false;  // no plan has fewer steps (Shortest, Joint)
  size_t fewest_possible = 0;    // proven: no plan has fewer steps than this (Shortest, Joint; 0 = not known)
  int failed_scene = 0;         // 1-based targets scene that could not be reached, 0 when solved
  std::string reason;           // why not, in words
};

class OfflinePlanner {
 public:
  // Compiles the targets against the world; a target naming a thing the kitchen lacks, or an
  // attribute a thing cannot have, throws Error(BadInput) with the targets file and JSON path.
  OfflinePlanner(const World& world, const Targets& targets, PlannerSettings settings = {});

  // From the world's initial state, or from `start` with the scenes before `first_scene`
  // (0-based index into Targets::scenes) taken as done: re-planning after a failed step.
  PlanResult plan() const { return plan(world_->initial_state(), 0); }
  PlanResult plan(const WorldState& start, size_t first_scene) const;

  // Do the targets of scene `scene` (0-based) hold in `state`? Irrelevant scenes always hold.
  bool satisfied(const WorldState& state, size_t scene) const;
  // The targets of `scene` that `state` misses, in words ("onion: status must be cut, is whole").
  std::vector<std::string> unmet(const WorldState& state, size_t scene) const;

  const PlannerSettings& settings() const { return settings_; }

 private:
  struct Check {
    EntityId entity = 0;
    AttributeCode attribute = AttributeCode::Place;  // Place, Holding, Declared or Contents
    uint8_t declared = 0;
    EntityId value = 0;                 // entity id or value index
    std::vector<EntityId> members;      // Contents: exactly these objects
    std::string text;                   // "onion status cut"
    // Declared: the latest earlier scene (index into scenes_) with a target on the same thing's
    // same attribute, and the value it wants there; kNoScene when none.
    size_t previous_scene = kNoScene;
    EntityId previous_value = 0;
  };
  static constexpr size_t kNoScene = static_cast<size_t>(-1);
  struct ObjectGoal {
    size_t object = 0;              // object index
    // Per abstract node, lower bounds on the actions changing the object on its way (255 =
    // unreachable): all of them; those of exclusive motions, which change it and nothing else
    // (Pick, Place, Cut); of those, the ones putting it into a hand (Pick) and the ones neither
    // putting it into nor taking it out of a hand (Cut); those of shared motions, which may change
    // several things (Pour, Mix, Cook); and the pours out of containers that are no goal object's
    // of the same goals (each needs its container picked up after the object went in).
    // stirs: the shared ones that move nothing (Mix, Cook).
    std::vector<uint8_t> distance, exclusive, picks, changes, shared, stirs, pour_picks;
    // Per abstract node, bit k: every way pours the object out of pour_containers_[k] (a cut onion
    // leaves the board only so); pick_bits: the containers that are no tools (a tool's pick is
    // counted as a missing tool use); the heuristic also leaves out those goal objects whose own
    // way still counts a pick of them.
    // repick_bits (chains only), per abstract node, bit k: pour_containers_[k] must be picked after
    // the last pick its own way to its targets needs (mark_repicks).
    std::vector<uint32_t> forced_pours, repick_bits;
    uint32_t pick_bits = 0;
    std::vector<std::vector<uint8_t>> without_pours;  // per pour container: distance with its pours taken away
    std::vector<bool> goal;         // abstract nodes where this scene's targets on it hold
    std::vector<bool> may_end_in;   // per entity: the place of some goal node
  };
  struct Edge {
    // Shared: by a motion that may change other things too, Pour: one that moves everything in
    // the object's container; the others change the object alone, and Pick puts it into a hand,
    // Put takes it out of one, Change does neither.
    enum Kind : uint8_t { Shared, Pour, Pick, Put, Change };
    uint16_t from = 0;  // abstract node
    Kind kind = Shared;
  };
  struct CompiledScene {
    size_t index = 0;  // into Targets::scenes
    std::vector<Check> checks;
    std::vector<ObjectGoal> goals;  // distances to this scene's targets alone
    std::vector<ObjectGoal> chain;  // distances through this scene's and every later scene's targets, in order
  };
  // How a motion's variables are bound when successors are generated: a variable is either taken
  // from its domain or read off one bound before it (the place of an object, what a hand holds);
  // each condition is checked as soon as its variables are bound.
  struct BindStep {
    uint8_t variable = 0;
    uint8_t source = 0;
    enum How : uint8_t { Enumerate, PlaceOf, HeldBy } how = Enumerate;
    bool destination = false;      // an effect sets a place to this variable
    int8_t moved = -1;             // the variable whose place it sets, when that is one thing
    std::vector<EntityId> domain;  // Enumerate: the values in tie-break order
    std::vector<uint16_t> checks;
  };

  bool holds(const WorldState& state, const Check& check) const;
  size_t abstract_node(const WorldState& state, size_t object) const;
  void build_projection(size_t object);
  bool fixed_conditions_hold(const CompiledMotion& motion, const std::array<EntityId, kMaxVariables>& forced) const;
  std::vector<bool> goal_nodes(size_t object, const std::vector<const Check*>& checks) const;
  // Shortest distances to the goal nodes, each goal node starting at its `initial` cost and an
  // edge costing cost(edge), 0 or 1; an edge costing kFar is not taken.
  template <typename Cost>
  std::vector<uint8_t> distances_to(size_t object, const std::vector<bool>& goal, const std::vector<uint8_t>& initial,
                                    Cost&& cost) const;
  // Every cost to `goal`, and from there on to `later`'s goals when it is given (a chain);
  // goal_objects: per entity, is it an object of the same goals?
  ObjectGoal costs_to(size_t object, std::vector<bool> goal, std::vector<bool> may_end_in, const ObjectGoal* later,
                      const std::vector<bool>& goal_objects) const;
  void plan_bindings();
  void mark_repicks();
  // Per entity: may a motion variable that is enumerated take it (relevance for scenes from
  // `first` on, in `state`)? Destination variables also skip all but the first free region.
  struct Relevance {
    std::vector<bool> any, destination;
  };
  Relevance relevant_things(const WorldState& state, size_t first) const;
  template <typename Visit>
  void successors(const WorldState& state, const Relevance& relevance, Visit&& visit) const;
  // Lower bound on the actions still needed for scenes [first, last) (last = first + 1 or all);
  // kUnreachable for a dead end.
  unsigned heuristic(const WorldState& state, size_t first, size_t last) const;
  // Lower bound on the stirs (Mix, Cook) scenes [first, last) still need, from the targets alone.
  // Where a target wants a stir value (stir_value_) that the thing lacks at its previous target on
  // that attribute (or now, for the first), a stir setting the value happens in that window of
  // scenes. One stir serves every window of its value it lies in, so per value the count is the
  // most windows that do not overlap (beef cooked by scene 5, seasoning cooked in scene 7: two
  // Cooks); the values add up, since no stir sets two of them.
  unsigned stir_windows(const WorldState& state, size_t first, size_t last) const;
  // Sum over objects of their distances through every scene from `scene` on: the tie-break that
  // prefers, among equally short ways, end states closer to the later targets.
  unsigned future_cost(const WorldState& state, size_t scene) const;
  // A* from `start` (at scene `first`) until scene `last` is reached in a state not in `excluded`,
  // by a plan of fewer than `bound` actions. prune_dead_ends: cut states from which some later
  // scene is unreachable. fewest_possible: the largest f taken from the open list, or `bound`
  // when the search ran out of states; with last = all scenes, no plan is shorter.
  PlanResult search(const WorldState& start, size_t first, size_t last, bool prune_dead_ends,
                    const std::vector<WorldState>& excluded, size_t budget, unsigned bound) const;
  bool explain_unreachable(const WorldState& start, size_t first, PlanResult& result) const;
  std::string scene_name(size_t compiled) const;
  // Where a search for a shorter rest of the plan `actions` (through `states`) may pay, latest first:
  // before each pick that starts a hold of a thing the plan parks later, putting it down and
  // picking it up again with no step using it in between (gyudon's spatula, put back between the
  // Cooks so that the same hand can take the chopsticks). Step indices into `actions`.
  std::vector<size_t> parked_holds(const std::vector<WorldState>& states, const std::vector<Action>& actions) const;
  // Shortest: from each of parked_holds but the start (the proof searches from there), latest
  // first, a joint search through the remaining scenes for a rest shorter than the plan's
  // (f >= its length cut), suffix_expansions states in all, taken off `budget` too; a rest it
  // finds replaces the plan's, and the positions are found again.
  void shorten_suffixes(const WorldState& start, PlanResult& result, size_t& budget) const;
  // `budget`: expansions left for the whole plan() call, shared by every search it runs.
  // after_end_state: `start` is one of the previous scene's end states, which may be exchanged; a
  // search from one gets budget / (max_backtracks + 1) / share_divisor expansions at most.
  PlanResult scene_by_scene(const WorldState& start, size_t scene, bool lookahead, size_t& budget,
                            bool after_end_state, size_t share_divisor) const;

  const World* world_;
  const Targets* targets_;
  PlannerSettings settings_;
  std::vector<CompiledScene> scenes_;  // relevant scenes with targets, in order
  size_t value_combinations_ = 1;      // abstract node = place * value_combinations_ + values
  std::vector<size_t> value_multipliers_;
  std::vector<std::vector<BindStep>> binding_plans_;  // per motion
  std::vector<EntityId> hands_;
  std::vector<std::vector<uint16_t>> tool_use_for_value_;  // per declared attribute, per value
  std::vector<bool> tool_use_;                             // per use: some value needs a held tool of it
  std::vector<EntityId> pour_containers_;                  // the first 32 containers
  std::vector<uint32_t> pour_container_bit_;               // per entity: its bit in forced_pours, or 0
  // Per object, per abstract node: the nodes with an edge into it; empty for untargeted objects.
  std::vector<std::vector<std::vector<Edge>>> edges_into_;
  // Per object, per abstract node: no motion of the object itself takes it out of its place from
  // here (seasoning in the sauce cup cannot be picked), so it leaves only with its container.
  std::vector<std::vector<bool>> sealed_in_place_;
  // Every motion that moves a container's contents needs the container in a hand (Pour), so a
  // sealed object's container must be picked up: an action none of the object's distances counts.
  bool contents_move_from_hand_ = true;
  // And nothing goes into a container in a hand (a move into a thing needs a hand to reach it,
  // and nothing held stands in a region): so every pour out of a container after the object went
  // in needs its own pick of that container.
  bool pour_needs_pick_ = true;
  // Every motion's effects are on one variable (or its contents): then an action pours out of one
  // container at most, and a pour is no stir of other things.
  bool one_variable_a_motion_ = true;
  // A hand holds one thing: every motion that puts a thing into a hand needs it empty, and only a
  // motion of the held thing itself takes it out. So the puts are at least the picks less the
  // hands empty now.
  bool one_thing_a_hand_ = true;
  // Per declared attribute, per value: every motion that sets it is a stir (its effects set one
  // value of the contents of a container and move nothing), so an action setting it is no pour
  // and changes no thing alone, and sets no other such value (stir_windows).
  std::vector<std::vector<bool>> stir_value_;
  std::vector<EntityId> home_region_;  // per entity: the region the kitchen file puts it on, or kNoEntity
};

}  // namespace foonkb::task
