# Precompiled headers, so that the heavy third-party headers are parsed once per group of targets
# instead of once per source file: nlohmann/json (in over half of the sources) everywhere, plus
# CLI11 for the executable and the benchmarks, Catch2 for the tests. The set is kept lean on
# purpose: with GCC, loading a large precompiled header costs more than it saves in files that
# do not use most of it (measured; see docs/tests.md).
# Only third-party headers go in, never the project's own: editing a project header rebuilds no
# precompiled header, and a source still has to include the project headers it uses.
# Configure with -DCMAKE_DISABLE_PRECOMPILE_HEADERS=ON to check that every file includes what it uses.
#
# foonkb_precompile_headers(<target> [<extra headers...>])
#   gives <target> its own precompiled header: nlohmann/json plus the extra headers.
# foonkb_reuse_precompiled_headers(<target> FROM <owner>)
#   compiles <target> with <owner>'s precompiled header; GCC accepts it because every target has
#   the same language, optimisation and warning flags, and the -D definitions that differ
#   (FOONKB_*) appear in none of these headers.
function(foonkb_precompile_headers target)
  target_precompile_headers(${target} PRIVATE <nlohmann/json.hpp> ${ARGN})
endfunction()

function(foonkb_reuse_precompiled_headers target)
  cmake_parse_arguments(PARSE_ARGV 1 REUSE "" "FROM" "")
  target_precompile_headers(${target} REUSE_FROM ${REUSE_FROM})
endfunction()
