// Pattern: the regular expressions of JSON Schema's "pattern" and "patternProperties", matched in
// time linear in the text (a Pike VM over the code points, no backtracking, no recursion on the
// text), so that a 50,000-character value cannot overflow the stack as std::regex does. A search
// takes time proportional to the text's length times the compiled program's size, which is bounded
// (2,000 instructions; the shipped schemas' patterns take under 100).
//
// Syntax, the ECMAScript subset schemas use: literals, ".", "^", "$", groups "(...)" and "(?:...)",
// "|", the quantifiers "*", "+", "?", "{n}", "{n,}", "{n,m}" (a lazy "?" after one is accepted;
// it cannot change whether a text matches), classes "[...]" and "[^...]" with ranges, the escapes
// \d \D \w \W \s \S \t \n \r \f \v \0 \xHH \uHHHH and escaped punctuation. Back-references,
// look-around and \b are refused when compiling.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace foonkb {

class Pattern {
 public:
  // Throws std::invalid_argument saying what is wrong with `pattern`.
  explicit Pattern(std::string_view pattern);

  // Does the pattern match anywhere in `text` (regex_search semantics; "^...$" for the whole text)?
  bool search(std::string_view text) const;

  struct CharacterSet {
    std::vector<std::pair<char32_t, char32_t>> ranges;  // inclusive
    bool negated = false;
    bool contains(char32_t c) const;
  };
  struct Instruction {
    enum Kind { Character, Split, Jump, LineStart, LineEnd, Match } kind;
    int set = -1;          // Character: index into sets_
    int next = -1, alternative = -1;  // Split: both; Jump: next
  };

 private:
  std::vector<CharacterSet> sets_;
  std::vector<Instruction> program_;
  friend class PatternCompiler;
};

}  // namespace foonkb
