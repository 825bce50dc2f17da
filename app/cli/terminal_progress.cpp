#include "app/cli/terminal_progress.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace foonkb::cli {

TerminalProgress::TerminalProgress() : tty_(isatty(fileno(stderr)) != 0) {}

TerminalProgress::~TerminalProgress() {
  if (showing_) std::cerr << "\r\033[K" << std::flush;
}

void TerminalProgress::update(std::string_view line) {
  if (!tty_) return;
  std::cerr << "\r\033[K" << line << std::flush;
  showing_ = true;
}

void TerminalProgress::done(std::string_view line) {
  if (tty_) std::cerr << "\r\033[K";
  std::cerr << line << "\n";
  showing_ = false;
}

}  // namespace foonkb::cli
