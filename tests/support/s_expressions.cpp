#include "tests/support/s_expressions.h"

#include <stdexcept>

namespace foonkb::test {

std::string SExpression::head() const {
  return is_list && !items.empty() && !items.front().is_list ? items.front().atom : std::string();
}

const SExpression* SExpression::find(std::string_view wanted) const {
  for (const SExpression& item : items)
    if (item.head() == wanted) return &item;
  return nullptr;
}

std::vector<const SExpression*> SExpression::find_all(std::string_view wanted) const {
  std::vector<const SExpression*> found;
  for (const SExpression& item : items)
    if (item.head() == wanted) found.push_back(&item);
  return found;
}

const SExpression* SExpression::after(std::string_view keyword) const {
  for (size_t i = 0; i + 1 < items.size(); ++i)
    if (!items[i].is_list && items[i].atom == keyword) return &items[i + 1];
  return nullptr;
}

std::vector<SExpression> read_s_expressions(std::string_view text) {
  std::vector<SExpression> stack(1);
  stack.front().is_list = true;
  std::string atom;
  auto end_atom = [&] {
    if (atom.empty()) return;
    SExpression item;
    item.atom = atom;
    stack.back().items.push_back(std::move(item));
    atom.clear();
  };
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ';') {
      end_atom();
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (c == '(') {
      end_atom();
      stack.emplace_back().is_list = true;
    } else if (c == ')') {
      end_atom();
      if (stack.size() < 2) throw std::runtime_error("a ')' closes nothing at offset " + std::to_string(i));
      SExpression done = std::move(stack.back());
      stack.pop_back();
      stack.back().items.push_back(std::move(done));
    } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      end_atom();
    } else {
      atom += (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
    }
  }
  end_atom();
  if (stack.size() != 1) throw std::runtime_error("a '(' is never closed");
  return std::move(stack.front().items);
}

}  // namespace foonkb::test
