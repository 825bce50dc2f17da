// The universe snapshot: the whole Universe as one compact value, which the SQLite store keeps in
// table universe_snapshot, rewritten by every write transaction before it commits (so never stale),
// for a command's start-up: reading it is one row instead of a scan of twelve tables (about a
// seventh of the instructions on the corpus). Private to src/store.
// Layout: "foonkb-universe-1", then every distinct string once (count, then length and bytes
// each), then the objects, units and recipes as unsigned LEB128 numbers, strings by their index
// in that list. Dataset ids are stored plus one (-1, none, is 0).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "src/model/universe.h"

namespace foonkb {

std::string encode_universe(const Universe& universe);
// The universe `encoded` holds; nullopt when it is not a snapshot of this layout, or is cut short
// or inconsistent (an index out of range): the caller reads the tables instead.
std::optional<Universe> decode_universe(std::string_view encoded);

}  // namespace foonkb
