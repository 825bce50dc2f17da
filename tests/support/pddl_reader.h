// A PDDL domain and problem as the PDDL tests look at them: read with the s-expression reader,
// their actions, declared predicates (with arities), constants and objects, and the facts of the
// problem. problems() lists every predicate use that is not declared, or not with that many
// arguments, and every name that is neither a variable nor a declared constant or object.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "tests/support/s_expressions.h"

namespace foonkb::test {

struct PddlTask {
  SExpression domain, problem;
  std::vector<const SExpression*> actions;  // the domain's :action lists
  std::map<std::string, size_t> predicates;  // name -> arity
  std::map<std::string, std::string> names;  // constants and objects -> type
  std::vector<const SExpression*> init;      // the problem's :init facts
  const SExpression* goal = nullptr;         // the problem's goal formula

  // The domain and the problem, in the two texts given (each one "(define ...)").
  static PddlTask read(std::string_view domain_text, std::string_view problem_text);
  // What is used but not declared, one line each; empty when the task is consistent.
  std::vector<std::string> problems() const;
  // The conjuncts of a formula: the items of an (and ...), else the formula alone.
  static std::vector<const SExpression*> conjuncts(const SExpression& formula);
};

// An atom or a list as PDDL text: "(place onion cutting_board)".
std::string text_of(const SExpression& expression);

}  // namespace foonkb::test
