// Skipping a test that cannot run. Catch2 v2 has no skipped result, so skip_test prints why and ends
// the process with the exit code that tests/CMakeLists.txt gives CTest as SKIP_RETURN_CODE. CTest runs
// every test case in a process of its own, so the skip ends that test case alone (a test binary run
// by hand stops at the first skip). Under CI=true nothing may be skipped: the test fails instead.
#pragma once

#include <string>

namespace foonkb::test {

[[noreturn]] void skip_test(const std::string& reason);

}  // namespace foonkb::test
