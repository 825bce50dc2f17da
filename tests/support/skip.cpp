#include "tests/support/skip.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <iostream>

namespace foonkb::test {

namespace {

bool continuous_integration() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

}  // namespace

void skip_test(const std::string& reason) {
  if (continuous_integration()) {
    FAIL(reason << " (CI=true: a test that cannot run fails)");
    std::exit(EXIT_FAILURE);  // FAIL returns under Catch's --nothrow
  }
  std::cout << "skipped: " << reason << std::endl;
  std::exit(FOONKB_TEST_SKIP_EXIT_CODE);
}

}  // namespace foonkb::test
