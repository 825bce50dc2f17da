// Progress on the terminal's standard error: one rewritten line on a TTY, milestone lines
// otherwise (a log file gets no counters).
#pragma once

#include "app/pipeline/progress.h"

namespace foonkb::cli {

class TerminalProgress final : public pipeline::Progress {
 public:
  TerminalProgress();
  ~TerminalProgress() override;  // clears an update still showing
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

  void update(std::string_view line) override;
  void done(std::string_view line) override;

 private:
  bool tty_;
  bool showing_ = false;  // an update is on the line
};

}  // namespace foonkb::cli
