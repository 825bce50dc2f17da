// The shipped data files (data/) the planner's readers check their input against: the motion
// library, the dual-UR3e kitchen and the general cooking words, each read once per process.
// FOONKB_FUZZ_DATA_DIR is the source tree's data/ (tests/fuzz/CMakeLists.txt).
#pragma once

#include <filesystem>

#include "planner/task/environment.h"
#include "planner/task/motion_library.h"
#include "src/model/lexicon.h"

namespace foonkb::fuzz {

inline const std::filesystem::path kDataDir = FOONKB_FUZZ_DATA_DIR;

inline const task::MotionLibrary& shipped_library() {
  static const task::MotionLibrary library = task::MotionLibrary::load(kDataDir / "motion_library.json");
  return library;
}

inline const task::Environment& shipped_kitchen() {
  static const task::Environment kitchen =
      task::Environment::load(kDataDir / "environments" / "dual_ur3e.json", shipped_library());
  return kitchen;
}

inline const Lexicon& shipped_lexicon() {
  static const Lexicon lexicon = Lexicon::load(kDataDir / "lexicon.json");
  return lexicon;
}

}  // namespace foonkb::fuzz
