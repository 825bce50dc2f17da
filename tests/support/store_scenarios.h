// Store scenarios that SQLite (store_merge_test) and PostgreSQL (postgres_store_test) both run, each
// backend with its own snapshot of the universe (a database dump, a description). Header-only, as
// store_recipes.h.
#pragma once

#include <catch2/catch.hpp>
#include <functional>
#include <string>

#include "src/model/error.h"
#include "src/store/store.h"
#include "tests/support/store_recipes.h"

namespace foonkb::test {

// A failing transaction leaves the universe as `snapshot` saw it before; merging again works (the
// caches were dropped with the rollback); a failing nested transaction, a savepoint, undoes only its
// own work.
inline void check_rollbacks(Store& store, const std::function<std::string()>& snapshot) {
  store.merge(recipe_from_text("a", kCut));
  const std::string before = snapshot();
  CHECK_THROWS_WITH(store.transaction([&] {
    store.merge(recipe_from_text("b", kFry + kServe));
    throw Error(ErrorKind::BadInput, "the next file is bad");
  }), "the next file is bad");
  CHECK(snapshot() == before);
  CHECK(store.merge(recipe_from_text("b", kFry + kServe)).units_new == 2);
  CHECK(store.stats().units == 3);
  store.transaction([&] {
    store.merge(recipe_from_text("c", kServe + kCut));
    CHECK_THROWS(store.transaction([&] {
      store.merge(recipe_from_text("d", "O20\tegg\t0\nM21\tcrack\nO20\tegg\t0\nS22\tcracked\n//\n"));
      throw Error(ErrorKind::BadInput, "bad");
    }));
  });
  CHECK(store.stats().recipes == 3);
  CHECK(store.stats().units == 3);
}

}  // namespace foonkb::test
