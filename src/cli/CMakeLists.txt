# The foonkb executable: one source file per command.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(foonkb ${cli_sources})
target_link_libraries(foonkb PRIVATE foonkb_layers CLI11::CLI11 foonkb_warnings)
foonkb_precompile_headers(foonkb <CLI/CLI.hpp>)  # the benchmarks reuse it (bench/CMakeLists.txt)
# Every command file instantiates the same few hundred CLI11 functions, and at -O3 compiling
# them is most of each file's time; two unity sources compile them twice instead of 13 times.
set_target_properties(foonkb PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 7)
