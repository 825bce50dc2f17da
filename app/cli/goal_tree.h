// The task tree of a goal as `tree` retrieves it, shared with `view --goal`: the command-line options
// that name the goal, its kitchen and the retrieval, and the retrieval from the knowledge base.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "src/graph/task_tree.h"
#include "src/model/universe.h"

namespace foonkb::cli {

struct GoalTreeOptions {
  std::string goal;
  std::vector<std::string> states;
  std::string kitchen, costs, strategy = "optimal";
  int level = 3;
};

// Adds --goal, --state, --kitchen, --strategy, --costs and --level; returns --goal.
CLI::Option* add_goal_tree_options(CLI::App& command, GoalTreeOptions& options);

struct GoalTree {
  Universe universe;
  Goal goal;
  TaskTree tree;  // units in cooking order
  size_t kitchen_objects = 0;  // the object nodes the kitchen has
  bool default_kitchen = false;  // no --kitchen: every recipe's starting items
};

// The tree of `options` from the knowledge base at `database` (Error(NotFound) when there is none);
// a kitchen item the universe lacks is named on the standard error and ignored.
GoalTree retrieve_goal_tree(const std::filesystem::path& database, const GoalTreeOptions& options);

}  // namespace foonkb::cli
