// A universe described without its row ids, for comparing two stores (SQLite and PostgreSQL, a
// concurrent import and a sequential one): equal descriptions hold the same knowledge and provenance.
#pragma once

#include <string>

#include "src/store/store.h"

namespace foonkb::test {

// Counts, top lists, object and unit keys, dataset ids, every source (oldest first) with its
// occurrences, spans and goals, recipe summaries, next dataset ids and a few searches.
std::string description(Store& store);

}  // namespace foonkb::test
