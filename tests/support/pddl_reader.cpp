#include "tests/support/pddl_reader.h"

#include <stdexcept>

namespace foonkb::test {
namespace {

SExpression only_definition(std::string_view text) {
  std::vector<SExpression> all = read_s_expressions(text);
  if (all.size() != 1 || all.front().head() != "define")
    throw std::runtime_error("expected one (define ...), found " + std::to_string(all.size()) + " expressions");
  return std::move(all.front());
}

// A typed list "a b - t c - u" into name -> type (untyped names are objects).
void typed_names(const SExpression& list, size_t from, std::map<std::string, std::string>& into) {
  std::vector<std::string> pending;
  for (size_t i = from; i < list.items.size(); ++i) {
    const SExpression& item = list.items[i];
    if (!item.is_list && item.atom == "-" && i + 1 < list.items.size()) {
      const std::string type = text_of(list.items[++i]);
      for (const std::string& name : pending) into[name] = type;
      pending.clear();
    } else {
      pending.push_back(text_of(item));
    }
  }
  for (const std::string& name : pending) into[name] = "object";
}

// The number of names a typed parameter list declares.
size_t parameter_count(const SExpression& predicate) {
  std::map<std::string, std::string> parameters;
  typed_names(predicate, 1, parameters);
  return parameters.size();
}

void check_formula(const PddlTask& task, const SExpression& formula, std::vector<std::string>& found) {
  if (!formula.is_list) {
    found.push_back("an atom where a formula belongs: " + formula.atom);
    return;
  }
  const std::string head = formula.head();
  if (head == "and" || head == "or" || head == "not" || head == "imply" || head == "when") {
    for (size_t i = 1; i < formula.items.size(); ++i) check_formula(task, formula.items[i], found);
    return;
  }
  if (head == "forall" || head == "exists") {
    for (size_t i = 2; i < formula.items.size(); ++i) check_formula(task, formula.items[i], found);
    return;
  }
  const bool equality = head == "=";
  if (!equality) {
    auto declared = task.predicates.find(head);
    if (declared == task.predicates.end()) found.push_back("undeclared predicate: " + text_of(formula));
    else if (declared->second != formula.items.size() - 1) found.push_back("wrong arity: " + text_of(formula));
  }
  for (size_t i = 1; i < formula.items.size(); ++i) {
    const SExpression& argument = formula.items[i];
    if (argument.is_list || argument.atom.empty()) found.push_back("a list as an argument: " + text_of(formula));
    else if (argument.atom[0] != '?' && !task.names.count(argument.atom))
      found.push_back("undeclared name " + argument.atom + " in " + text_of(formula));
  }
}

}  // namespace

std::string text_of(const SExpression& expression) {
  if (!expression.is_list) return expression.atom;
  std::string text = "(";
  for (size_t i = 0; i < expression.items.size(); ++i) text += (i ? " " : "") + text_of(expression.items[i]);
  return text + ")";
}

std::vector<const SExpression*> PddlTask::conjuncts(const SExpression& formula) {
  std::vector<const SExpression*> result;
  if (formula.head() == "and") {
    for (size_t i = 1; i < formula.items.size(); ++i) result.push_back(&formula.items[i]);
  } else {
    result.push_back(&formula);
  }
  return result;
}

PddlTask PddlTask::read(std::string_view domain_text, std::string_view problem_text) {
  PddlTask task;
  task.domain = only_definition(domain_text);
  task.problem = only_definition(problem_text);
  task.actions = task.domain.find_all(":action");
  if (const SExpression* predicates = task.domain.find(":predicates"))
    for (size_t i = 1; i < predicates->items.size(); ++i)
      task.predicates[predicates->items[i].head()] = parameter_count(predicates->items[i]);
  for (const SExpression* derived : task.domain.find_all(":derived"))
    if (derived->items.size() > 1 && !task.predicates.count(derived->items[1].head()))
      throw std::runtime_error("a derived predicate not declared: " + text_of(derived->items[1]));
  if (const SExpression* constants = task.domain.find(":constants")) typed_names(*constants, 1, task.names);
  if (const SExpression* objects = task.problem.find(":objects")) typed_names(*objects, 1, task.names);
  if (const SExpression* init = task.problem.find(":init"))
    for (size_t i = 1; i < init->items.size(); ++i) task.init.push_back(&init->items[i]);
  if (const SExpression* goal = task.problem.find(":goal"); goal && goal->items.size() == 2) task.goal = &goal->items[1];
  return task;
}

std::vector<std::string> PddlTask::problems() const {
  std::vector<std::string> found;
  const SExpression* domain_name = domain.find("domain");
  const SExpression* problem_domain = problem.find(":domain");
  if (!domain_name || !problem_domain || domain_name->items.size() != 2 || problem_domain->items.size() != 2 ||
      text_of(domain_name->items[1]) != text_of(problem_domain->items[1]))
    found.push_back("the problem's :domain is not the domain's name");
  for (const SExpression* action : actions) {
    for (const char* part : {":precondition", ":effect"})
      if (const SExpression* formula = action->after(part)) check_formula(*this, *formula, found);
  }
  for (const SExpression* derived : domain.find_all(":derived"))
    if (derived->items.size() == 3) check_formula(*this, derived->items[2], found);
  for (const SExpression* fact : init) check_formula(*this, *fact, found);
  if (!goal) found.push_back("no goal");
  else check_formula(*this, *goal, found);
  return found;
}

}  // namespace foonkb::test
