// The search keeps, as in the original: a FIFO queue of object nodes still to make, the set of what
// is available (kitchen + outputs of the units taken), and per queued object the subgoals it queued.
// Deterministic where the original depended on list order: candidate units are tried in ascending
// unit index (the order they entered the universe), and goal nodes in ascending index. The original
// stopped after re-meeting the goal a fixed number of times; here the search stops when a whole pass
// over the queue took no unit and queued nothing new, which is exactly when it can no longer progress.
#include "src/graph/greedy_retrieval.h"

#include <algorithm>
#include <deque>
#include <unordered_map>
#include <unordered_set>

namespace foonkb {
namespace {

std::optional<std::vector<size_t>> search(const RetrievalProblem& problem, size_t goal) {
  const Universe& universe = problem.graph.universe();
  std::unordered_set<size_t> made;
  auto available = [&](size_t object) { return problem.kitchen.has(object) || made.contains(object); };

  std::deque<size_t> queue{goal};
  std::unordered_set<size_t> queued{goal};
  std::unordered_map<size_t, std::vector<size_t>> subgoals;
  std::vector<size_t> taken;
  size_t stalled = 0;  // objects examined since the last progress

  while (!queue.empty() && !available(goal)) {
    const size_t object = queue.front();
    queue.pop_front();
    if (available(object)) {
      queued.erase(object);
      continue;
    }

    std::optional<size_t> chosen;
    bool queued_new = false;
    problem.graph.for_each_producer(object, [&](size_t unit) {
      if (chosen) return;
      bool ready = true;
      for (const UnitEdge& input : universe.units[unit].inputs) {
        if (available(input.object)) continue;
        ready = false;
        if (queued.insert(input.object).second) {
          queue.push_back(input.object);
          subgoals[object].push_back(input.object);
          queued_new = true;
        }
      }
      if (ready) chosen = unit;
    });

    if (chosen) {
      queued.erase(object);
      taken.push_back(*chosen);
      for (const UnitEdge& output : universe.units[*chosen].outputs) made.insert(output.object);
      // The subgoals queued for this object are not needed for it any more; an object that still
      // needs one queues it again when it is examined next.
      if (auto found = subgoals.find(object); found != subgoals.end()) {
        std::unordered_set<size_t> dropped(found->second.begin(), found->second.end());
        std::erase_if(queue, [&](size_t queued_object) { return dropped.contains(queued_object); });
        for (size_t dropped_object : dropped) queued.erase(dropped_object);
        subgoals.erase(found);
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
