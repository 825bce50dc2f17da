// GreedyRetrieval: the original FOON task-tree retrieval (Paulius et al. 2016). Breadth-first from
// the goal over the units that output it: the first unit whose inputs are all in the kitchen or
// already made is taken and its outputs count as made; the inputs it still lacks are queued as
// subgoals and searched the same way, until the goal is made.
#pragma once

#include "src/graph/retrieval.h"

namespace foonkb {

class GreedyRetrieval : public RetrievalStrategy {
 public:
  const char* name() const override { return "greedy"; }
  std::optional<TaskTree> solve(const RetrievalProblem& problem) const override;
};

}  // namespace foonkb
