// The search keeps, as in the original: a FIFO queue of object nodes still to make, the set of what
// is available (kitchen + outputs of the units taken), and per queued object the subgoals it queued.
// Deterministic where the original depended on list order: candidate units are tried in ascending
// unit index (the order they entered the universe), and goal nodes in ascending index. The original
// stopped after re-meeting the goal a fixed number of times; here the search stops when a whole pass
// over the queue took no unit and queued nothing new, which is exactly when it can no longer progress.
#include "src/graph/greedy_retrieval.h"

#include <algorithm>
#include <deque>

#include "src/graph/local_ids.h"

namespace foonkb {
namespace {

// What the search knows of each object node it meets, by dense local id.
struct Objects {
  LocalIds ids;
  std::vector<size_t> index;                    // local id -> universe index
  std::vector<char> made, queued, dropping;     // dropping: a subgoal being dropped from the queue
  std::vector<std::vector<uint32_t>> subgoals;  // the subgoals each object queued

  uint32_t local(size_t object) {
    const auto [id, inserted] = ids.emplace(object);
    if (inserted) {
      index.push_back(object);
      made.push_back(0);
      queued.push_back(0);
      dropping.push_back(0);
      subgoals.emplace_back();
    }
    return id;
  }
};

std::optional<std::vector<size_t>> search(const RetrievalProblem& problem, size_t goal_index) {
  const UniverseGraph& graph = problem.graph;
  Objects objects;
  auto available = [&](uint32_t object) { return objects.made[object] || problem.kitchen.has(objects.index[object]); };

  const uint32_t goal = objects.local(goal_index);
  std::deque<uint32_t> queue{goal};
  objects.queued[goal] = 1;
  std::vector<size_t> taken;
  size_t stalled = 0;  // objects examined since the last progress

  while (!queue.empty() && !available(goal)) {
    const uint32_t object = queue.front();
    queue.pop_front();
    if (available(object)) {
      objects.queued[object] = 0;
      continue;
    }

    std::optional<size_t> chosen;
    bool queued_new = false;
    for (uint32_t unit : graph.producers(objects.index[object])) {
      bool ready = true;
      for (uint32_t input_index : graph.inputs(unit)) {
        const uint32_t input = objects.local(input_index);
        if (available(input)) continue;
        ready = false;
        if (!objects.queued[input]) {
          objects.queued[input] = 1;
          queue.push_back(input);
          objects.subgoals[object].push_back(input);
          queued_new = true;
        }
      }
      if (ready) {
        chosen = unit;
        break;
      }
    }

    if (chosen) {
      objects.queued[object] = 0;
      taken.push_back(*chosen);
      for (uint32_t output : graph.outputs(*chosen)) objects.made[objects.local(output)] = 1;
      // The subgoals queued for this object are not needed for it any more; an object that still
      // needs one queues it again when it is examined next.
      std::vector<uint32_t> dropped = std::move(objects.subgoals[object]);
      objects.subgoals[object].clear();
      if (!dropped.empty()) {
        for (uint32_t subgoal : dropped) objects.dropping[subgoal] = 1;
        std::erase_if(queue, [&](uint32_t queued_object) { return objects.dropping[queued_object] != 0; });
        for (uint32_t subgoal : dropped) objects.dropping[subgoal] = objects.queued[subgoal] = 0;
      }
      stalled = 0;
      continue;
    }
    queue.push_back(object);  // still marked as queued: an object never queues itself twice
    stalled = queued_new ? 0 : stalled + 1;
    if (stalled >= queue.size()) break;
  }
  if (!available(goal)) return std::nullopt;
  return taken;
}

}  // namespace

std::optional<TaskTree> GreedyRetrieval::solve(const RetrievalProblem& problem) const {
  for (size_t goal : problem.goals)
    if (auto units = search(problem, goal))
      return make_task_tree(problem.graph, problem.kitchen, problem.costs, name(), goal, std::move(*units));
  return std::nullopt;
}

}  // namespace foonkb
