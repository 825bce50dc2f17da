# The foonkb executable: one source file per command.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(foonkb ${cli_sources})
target_link_libraries(foonkb PRIVATE foonkb_layers CLI11::CLI11 foonkb_warnings)
foonkb_precompile_headers(foonkb <CLI/CLI.hpp>)  # the benchmarks reuse it (bench/CMakeLists.txt)
