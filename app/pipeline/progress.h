// Progress: where a use case reports how far it got, in lines of words. update() replaces the
// previous update (a counter while frames decode); done() is a finished stage, a warning or a
// note, kept. The terminal sink lives with the command line (app/cli/terminal_progress.h).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace foonkb::pipeline {

class Progress {
 public:
  virtual ~Progress() = default;
  virtual void update(std::string_view line) = 0;
  virtual void done(std::string_view line) = 0;
};

// Keeps the done() lines and drops the updates: for callers that show nothing while it runs.
class ProgressLog final : public Progress {
 public:
  void update(std::string_view) override {}
  void done(std::string_view line) override { lines_.emplace_back(line); }
  const std::vector<std::string>& lines() const { return lines_; }

 private:
  std::vector<std::string> lines_;
};

}  // namespace foonkb::pipeline
