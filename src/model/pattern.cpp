#include "src/model/pattern.h"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "src/model/text.h"

namespace foonkb {
namespace {

// The parsed pattern: a small tree, compiled into the program afterwards.
struct Node {
  enum Kind { Empty, Set, LineStart, LineEnd, Sequence, Choice, Repeat } kind = Empty;
  Pattern::CharacterSet set;
  std::vector<Node> children;
  int fewest = 0, most = -1;  // Repeat; most -1: unbounded
};

constexpr int kMaxNesting = 100;        // groups inside groups
constexpr size_t kMaxProgram = 2'000;  // instructions after expanding {n,m}: a search takes time program × text

Pattern::CharacterSet set_of(std::vector<std::pair<char32_t, char32_t>> ranges, bool negated = false) {
  return {std::move(ranges), negated};
}

const std::vector<std::pair<char32_t, char32_t>> kDigits{{'0', '9'}};
const std::vector<std::pair<char32_t, char32_t>> kWord{{'0', '9'}, {'A', 'Z'}, {'_', '_'}, {'a', 'z'}};
const std::vector<std::pair<char32_t, char32_t>> kSpace{
    {'\t', '\r'}, {' ', ' '}, {0xA0, 0xA0}, {0x1680, 0x1680}, {0x2000, 0x200A}, {0x2028, 0x2029},
    {0x202F, 0x202F}, {0x205F, 0x205F}, {0x3000, 0x3000}, {0xFEFF, 0xFEFF}};

// The code points not in `ranges`.
std::vector<std::pair<char32_t, char32_t>> complement(std::vector<std::pair<char32_t, char32_t>> ranges) {
  std::sort(ranges.begin(), ranges.end());
  std::vector<std::pair<char32_t, char32_t>> result;
  char32_t next = 0;
  for (const auto& [low, high] : ranges) {
    if (low > next) result.push_back({next, low - 1});
    next = std::max<char32_t>(next, high + 1);
  }
  if (next <= 0x10FFFF) result.push_back({next, 0x10FFFF});
  return result;
}

class Parser {
 public:
  explicit Parser(std::u32string_view pattern) : text_(pattern) {}

  Node parse() {
    Node node = choice(0);
    if (at_ < text_.size()) fail("unbalanced ')'");
    return node;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw std::invalid_argument(why + " at character " + std::to_string(at_ + 1));
  }
  bool more() const { return at_ < text_.size(); }
  char32_t peek() const { return text_[at_]; }

  Node choice(int nesting) {
    if (nesting > kMaxNesting) fail("groups nested too deeply");
    Node first = sequence(nesting);
    if (!more() || peek() != U'|') return first;
    Node node{Node::Choice};
    node.children.push_back(std::move(first));
    while (more() && peek() == U'|') {
      ++at_;
      node.children.push_back(sequence(nesting));
    }
    return node;
  }

  Node sequence(int nesting) {
    Node node{Node::Sequence};
    while (more() && peek() != U'|' && peek() != U')') node.children.push_back(quantified(atom(nesting)));
    return node;
  }

  Node atom(int nesting) {
    const char32_t c = text_[at_++];
    switch (c) {
      case U'^': return Node{Node::LineStart};
      case U'$': return Node{Node::LineEnd};
      case U'.': return Node{Node::Set, set_of({{'\n', '\n'}, {'\r', '\r'}, {0x2028, 0x2029}}, true)};
      case U'[': return Node{Node::Set, bracket()};
      case U'(': {
        if (more() && peek() == U'?') {
          if (at_ + 1 < text_.size() && text_[at_ + 1] == U':') at_ += 2;
          else fail("look-around and named groups are not supported");
        }
        Node inside = choice(nesting + 1);
        if (!more() || peek() != U')') fail("missing ')'");
        ++at_;
        return inside;
      }
      case U')': fail("unbalanced ')'");
      case U'*': case U'+': case U'?': fail("nothing to repeat");
      case U'{':
        if (more() && (peek() >= U'0' && peek() <= U'9')) fail("nothing to repeat");
        return literal(c);
      case U'\\': return Node{Node::Set, escape(false)};
      default: return literal(c);
    }
  }

  static Node literal(char32_t c) { return Node{Node::Set, set_of({{c, c}})}; }

  // After a backslash; `in_class`: inside [...], where \b would be a backspace.
  Pattern::CharacterSet escape(bool in_class) {
    if (!more()) fail("a pattern cannot end in '\\'");
    const char32_t c = text_[at_++];
    switch (c) {
      case U'd': return set_of(kDigits);
      case U'D': return set_of(complement(kDigits));
      case U'w': return set_of(kWord);
      case U'W': return set_of(complement(kWord));
      case U's': return set_of(kSpace);
      case U'S': return set_of(complement(kSpace));
      case U't': return set_of({{'\t', '\t'}});
      case U'n': return set_of({{'\n', '\n'}});
      case U'r': return set_of({{'\r', '\r'}});
      case U'f': return set_of({{'\f', '\f'}});
      case U'v': return set_of({{'\v', '\v'}});
      case U'0': return set_of({{0, 0}});
      case U'x': { const char32_t value = hex(2); return set_of({{value, value}}); }
      case U'u': { const char32_t value = hex(4); return set_of({{value, value}}); }
      case U'b':
        if (in_class) return set_of({{'\b', '\b'}});
        fail("\\b is not supported");
      default:
        if ((c >= U'0' && c <= U'9') || (c >= U'A' && c <= U'Z') || (c >= U'a' && c <= U'z'))
          fail(std::string("\\") + static_cast<char>(c) + " is not supported");
        return set_of({{c, c}});
    }
  }

  char32_t hex(int length) {
    char32_t value = 0;
    for (int i = 0; i < length; ++i) {
      if (!more()) fail("expected hexadecimal digits");
      const char32_t c = text_[at_++];
      const int digit = c >= U'0' && c <= U'9' ? static_cast<int>(c - U'0')
                      : c >= U'a' && c <= U'f' ? static_cast<int>(c - U'a' + 10)
                      : c >= U'A' && c <= U'F' ? static_cast<int>(c - U'A' + 10) : -1;
      if (digit < 0) fail("expected hexadecimal digits");
      value = value * 16 + static_cast<char32_t>(digit);
    }
    return value;
  }

  // After '[': the class up to its ']'.
  Pattern::CharacterSet bracket() {
    Pattern::CharacterSet set;
    if (more() && peek() == U'^') {
      set.negated = true;
      ++at_;
    }
    while (true) {
      if (!more()) fail("missing ']'");
      if (peek() == U']') break;  // "[]" matches nothing, "[^]" anything, as in ECMAScript
      const auto single = [&](char32_t& out) {
        if (peek() == U'\\') {
          ++at_;
          Pattern::CharacterSet escaped = escape(true);
          if (escaped.ranges.size() == 1 && escaped.ranges[0].first == escaped.ranges[0].second) {
            out = escaped.ranges[0].first;
            return true;
          }
          set.ranges.insert(set.ranges.end(), escaped.ranges.begin(), escaped.ranges.end());
          return false;  // a class escape such as \d: not a range end
        }
        out = text_[at_++];
        return true;
      };
      char32_t low;
      if (!single(low)) continue;
      if (at_ + 1 < text_.size() && peek() == U'-' && text_[at_ + 1] != U']') {
        ++at_;
        char32_t high;
        if (!single(high)) fail("a range cannot end in a class escape");
        if (high < low) fail("range out of order");
        set.ranges.push_back({low, high});
      } else {
        set.ranges.push_back({low, low});
      }
    }
    ++at_;  // ']'
    return set;
  }

  Node quantified(Node node) {
    while (more()) {
      int fewest, most;
      const char32_t c = peek();
      if (c == U'*') { fewest = 0; most = -1; ++at_; }
      else if (c == U'+') { fewest = 1; most = -1; ++at_; }
      else if (c == U'?') { fewest = 0; most = 1; ++at_; }
      else if (c == U'{' && braces(fewest, most)) {}
      else return node;
      if (more() && peek() == U'?') ++at_;  // lazy: the same texts match
      if (node.kind == Node::LineStart || node.kind == Node::LineEnd) fail("nothing to repeat");
      Node repeat{Node::Repeat};
      repeat.fewest = fewest;
      repeat.most = most;
      repeat.children.push_back(std::move(node));
      node = std::move(repeat);
    }
    return node;
  }

  // "{n}", "{n,}", "{n,m}" at at_: true and past it; false (a literal '{') otherwise.
  bool braces(int& fewest, int& most) {
    size_t at = at_ + 1;
    const auto number = [&](int& value) {
      const size_t begin = at;
      value = 0;
      while (at < text_.size() && text_[at] >= U'0' && text_[at] <= U'9') {
        value = value * 10 + static_cast<int>(text_[at++] - U'0');
        if (value > 1000) fail("a repetition count above 1000");
      }
      return at > begin;
    };
    if (!number(fewest)) return false;
    most = fewest;
    if (at < text_.size() && text_[at] == U',') {
      ++at;
      if (!number(most)) most = -1;
    }
    if (at >= text_.size() || text_[at] != U'}') return false;
    if (most >= 0 && most < fewest) fail("repetition {n,m} with m < n");
    at_ = at + 1;
    return true;
  }

  std::u32string_view text_;
  size_t at_ = 0;
};

}  // namespace

// Turns the tree into Pike VM instructions.
class PatternCompiler {
 public:
  explicit PatternCompiler(Pattern& pattern) : pattern_(pattern) {}

  void compile(const Node& root) {
    emit(root);
    add({Pattern::Instruction::Match});
  }

 private:
  using Instruction = Pattern::Instruction;

  int add(Instruction instruction) {
    if (pattern_.program_.size() >= kMaxProgram) throw std::invalid_argument("the pattern is too large once its repetitions are expanded");
    pattern_.program_.push_back(instruction);
    return static_cast<int>(pattern_.program_.size()) - 1;
  }
  int here() const { return static_cast<int>(pattern_.program_.size()); }
  Instruction& at(int index) { return pattern_.program_[static_cast<size_t>(index)]; }

  void emit(const Node& node) {
    switch (node.kind) {
      case Node::Empty: return;
      case Node::Set:
        pattern_.sets_.push_back(node.set);
        add({Instruction::Character, static_cast<int>(pattern_.sets_.size()) - 1});
        return;
      case Node::LineStart: add({Instruction::LineStart}); return;
      case Node::LineEnd: add({Instruction::LineEnd}); return;
      case Node::Sequence:
        for (const Node& child : node.children) emit(child);
        return;
      case Node::Choice: {
        std::vector<int> jumps;
        for (size_t i = 0; i < node.children.size(); ++i) {
          if (i + 1 == node.children.size()) {
            emit(node.children[i]);
            break;
          }
          const int split = add({Instruction::Split});
          at(split).next = here();
          emit(node.children[i]);
          jumps.push_back(add({Instruction::Jump}));
          at(split).alternative = here();
        }
        for (int jump : jumps) at(jump).next = here();
        return;
      }
      case Node::Repeat: {
        const Node& body = node.children[0];
        for (int i = 0; i < node.fewest; ++i) emit(body);
        if (node.most < 0) {  // body*: split(body, out); body; jump split
          const int split = add({Instruction::Split});
          at(split).next = here();
          emit(body);
          add({Instruction::Jump, -1, split});
          at(split).alternative = here();
          return;
        }
        std::vector<int> splits;  // body? nested most - fewest times
        for (int i = node.fewest; i < node.most; ++i) {
          const int split = add({Instruction::Split});
          at(split).next = here();
          splits.push_back(split);
          emit(body);
        }
        for (int split : splits) at(split).alternative = here();
        return;
      }
    }
  }

  Pattern& pattern_;
};

bool Pattern::CharacterSet::contains(char32_t c) const {
  bool inside = false;
  for (const auto& [low, high] : ranges)
    if (c >= low && c <= high) {
      inside = true;
      break;
    }
  return inside != negated;
}

Pattern::Pattern(std::string_view pattern) {
  if (invalid_utf8_offset(pattern) != std::string_view::npos) throw std::invalid_argument("the pattern is not UTF-8");
  const std::u32string code_points = to_code_points(pattern);
  PatternCompiler(*this).compile(Parser(code_points).parse());
}

bool Pattern::search(std::string_view text) const {
  const std::u32string input = to_code_points(text);
  const size_t size = program_.size();
  // The threads at this position and the next, each instruction at most once (the generation says
  // whether it was added at this position): time linear in text length times program size.
  std::vector<int> current, next, pending;
  std::vector<size_t> added(size, static_cast<size_t>(-1));
  size_t generation = 0;
  // Follows jumps, splits and assertions from `start` with an explicit stack; true on a match.
  const auto add_thread = [&](int start, size_t position, std::vector<int>& threads) {
    pending.assign(1, start);
    while (!pending.empty()) {
      const int pc = pending.back();
      pending.pop_back();
      if (added[static_cast<size_t>(pc)] == generation) continue;
      added[static_cast<size_t>(pc)] = generation;
      const Instruction& instruction = program_[static_cast<size_t>(pc)];
      switch (instruction.kind) {
        case Instruction::Match: return true;
        case Instruction::Character: threads.push_back(pc); break;
        case Instruction::Jump: pending.push_back(instruction.next); break;
        case Instruction::Split:
          pending.push_back(instruction.alternative);
          pending.push_back(instruction.next);
          break;
        case Instruction::LineStart:
          if (position == 0) pending.push_back(pc + 1);
          break;
        case Instruction::LineEnd:
          if (position == input.size()) pending.push_back(pc + 1);
          break;
      }
    }
    return false;
  };
  for (size_t position = 0;; ++position) {
    // Unanchored: a match may start at every position.
    if (add_thread(0, position, current)) return true;
    if (position == input.size()) return false;
    ++generation;
    next.clear();
    for (int pc : current)
      if (sets_[static_cast<size_t>(program_[static_cast<size_t>(pc)].set)].contains(input[position]))
        if (add_thread(pc + 1, position + 1, next)) return true;
    current.swap(next);
    if (current.empty() && program_[0].kind == Instruction::LineStart) return false;  // "^..." failed
  }
}

}  // namespace foonkb
