// Small FOON text recipes for the store tests, which run the same scenarios on SQLite
// (store_merge_test) and PostgreSQL (postgres_store_test): a chain onion -> cut -> fry -> serve whose
// recipes share units, each recipe its own source. Header-only: the store test areas link the
// importers, the core test support does not.
#pragma once

#include <string>

#include "importers/foon_text.h"
#include "src/model/foon.h"
#include "tests/support/project_files.h"

namespace foonkb::test {

// The project's data/foon/<name>.txt, read as foonkb import reads it.
inline Recipe project_foon_recipe(const std::string& name) { return read_foon_text(project_recipe(name)).recipe; }

// `text` (FOON text) as the recipe of source `name` (kind foon-text, content hash "hash-of-<name>").
inline Recipe recipe_from_text(const std::string& name, const std::string& text) {
  Recipe recipe = parse_foon_text(text, name + ".txt").recipe;
  recipe.source = Source{"foon-text", name, name + ".txt", "hash-of-" + name};
  return recipe;
}

inline const std::string kCut = "O1\tonion\t0\nS2\twhole\nO3\tknife\t1\nM4\tcut\tAssumed\tAssumed\nO1\tonion\t0\nS5\tsliced\n//\n";
inline const std::string kFry =
    "O1\tonion\t0\nS5\tsliced\nO6\tpan\t0\nM7\tfry\t0:10\t0:20\nO1\tonion\t0\nS8\tfried\nS9\tin\t[pan]\n//\n";
inline const std::string kServe =
    "O1\tonion\t0\nS8\tfried\nS9\tin\t[pan]\nM10\tserve\t1:00\t1:05\nO11\tdish\t0\t7\nS12\tcontains\t{onion}\n//\n";

}  // namespace foonkb::test
