# The foonkb executable: one source file per command.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(foonkb ${cli_sources})
target_link_libraries(foonkb PRIVATE foonkb_pipeline foonkb_layers CLI11::CLI11 foonkb_warnings)
foonkb_precompile_headers(foonkb <CLI/CLI.hpp>)  # the benchmarks reuse it (bench/CMakeLists.txt)

# Every command file instantiates the same few hundred CLI11 functions, and at -O3 compiling them
# is most of each file's time, so the commands compile as two unity sources of about equal cost:
# the knowledge-base commands and the planner commands. A new command file outside both groups
# compiles on its own.
set(knowledge_base_sources main.cpp import_command.cpp stats_command.cpp
  recipes_command.cpp show_command.cpp search_command.cpp tree_command.cpp export_command.cpp)
set(planner_sources plan_command.cpp validate_command.cpp ingest_command.cpp motion_command.cpp)
set_source_files_properties(${knowledge_base_sources} PROPERTIES UNITY_GROUP knowledge_base)
set_source_files_properties(${planner_sources} PROPERTIES UNITY_GROUP planner)
set_target_properties(foonkb PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
