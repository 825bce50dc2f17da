// KeyIds, the merge's key->id cache: exact keys across growth, absent keys, clearing.
#include <catch2/catch.hpp>

#include <string>

#include "src/store/key_ids.h"

using foonkb::KeyIds;

TEST_CASE("KeyIds finds every key it was given across growth and nothing else") {
  KeyIds ids;
  CHECK(ids.empty());
  CHECK_FALSE(ids.find("onion").has_value());
  constexpr int kKeys = 100000;  // many times the first capacity: the table grows often
  for (int i = 0; i < kKeys; ++i) ids.insert("onion|sliced#" + std::to_string(i), i + 1);
  ids.insert("", -7);  // the empty key is a key like any other
  CHECK_FALSE(ids.empty());
  for (int i = 0; i < kKeys; i += 997) CHECK(ids.find("onion|sliced#" + std::to_string(i)) == i + 1);
  CHECK(ids.find("onion|sliced#99999") == kKeys);
  CHECK(ids.find("") == -7);
  CHECK_FALSE(ids.find("onion|sliced#100000").has_value());  // a prefix match is no match
  CHECK_FALSE(ids.find("onion|sliced#1234 ").has_value());
  CHECK_FALSE(ids.find("onion|sliced").has_value());

  ids.clear();
  CHECK(ids.empty());
  CHECK_FALSE(ids.find("onion|sliced#0").has_value());
  ids.insert("onion|sliced#0", 42);
  CHECK(ids.find("onion|sliced#0") == 42);
}
