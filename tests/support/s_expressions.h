// A small reader of s-expressions, enough for the PDDL foonkb writes: atoms and lists, ';' comments
// to the end of the line, atoms lower-cased (PDDL ignores case). The PDDL tests read the exported
// domain and problem with it and count what is in them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace foonkb::test {

struct SExpression {
  std::string atom;                // set for an atom
  std::vector<SExpression> items;  // a list's items
  bool is_list = false;

  // The list's first atom ("define", ":action", "and"), "" for an atom or an empty list.
  std::string head() const;
  // The first item list whose head is `head` (":predicates"); nullptr when none.
  const SExpression* find(std::string_view head) const;
  // Every item list whose head is `head` (each ":action").
  std::vector<const SExpression*> find_all(std::string_view head) const;
  // The item after the atom `keyword` (":precondition"); nullptr when none.
  const SExpression* after(std::string_view keyword) const;
};

// Every top-level expression of `text`; throws std::runtime_error on unbalanced parentheses.
std::vector<SExpression> read_s_expressions(std::string_view text);

}  // namespace foonkb::test
