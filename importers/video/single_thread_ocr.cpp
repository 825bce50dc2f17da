#include "importers/video/single_thread_ocr.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace foonkb::video {

void restart_with_single_omp_thread() {
  if (std::getenv("OMP_THREAD_LIMIT")) return;
  std::ifstream cmdline("/proc/self/cmdline", std::ios::binary);
  std::vector<std::string> arguments;
  for (std::string argument; std::getline(cmdline, argument, '\0');) arguments.push_back(argument);
  if (arguments.empty()) return;
  std::vector<char*> pointers;
  for (std::string& argument : arguments) pointers.push_back(argument.data());
  pointers.push_back(nullptr);
  setenv("OMP_THREAD_LIMIT", "1", 1);
  execv("/proc/self/exe", pointers.data());
}

}  // namespace foonkb::video
