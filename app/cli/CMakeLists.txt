# The command line: one source file per command. foonkb runs the knowledge-base commands itself
# and executes a helper beside it, foonkb-<command>, for each command that needs the video, motion
# or LLM stack (command.h), so that the other commands load none of those libraries.
add_library(foonkb_cli STATIC command_line.cpp terminal_progress.cpp)
target_link_libraries(foonkb_cli PUBLIC CLI11::CLI11 PRIVATE foonkb_model foonkb_exporters foonkb_warnings)
# On command_line.cpp alone: a definition of the whole target would be baked into the shared precompiled header.
set_source_files_properties(command_line.cpp PROPERTIES COMPILE_DEFINITIONS FOONKB_VERSION="${PROJECT_VERSION}")
foonkb_precompile_headers(foonkb_cli <CLI/CLI.hpp>)  # the executables and the benchmarks reuse it

# Every command file instantiates the same few hundred CLI11 functions, and at -O3 compiling them
# is most of each file's time, so each executable compiles as unity sources: foonkb's as two of
# about equal cost, so that neither core waits on the other.
add_executable(foonkb main.cpp import_command.cpp stats_command.cpp recipes_command.cpp plans_command.cpp
  show_command.cpp search_command.cpp tree_command.cpp goal_tree.cpp export_command.cpp view_command.cpp
  validate_command.cpp json_output.cpp db_command.cpp)
target_link_libraries(foonkb PRIVATE foonkb_cli foonkb_store foonkb_graph foonkb_importers foonkb_exporters
  foonkb_task foonkb_model foonkb_warnings)
set_source_files_properties(main.cpp import_command.cpp stats_command.cpp recipes_command.cpp plans_command.cpp
  show_command.cpp json_output.cpp db_command.cpp PROPERTIES UNITY_GROUP records)
set_source_files_properties(search_command.cpp tree_command.cpp goal_tree.cpp export_command.cpp view_command.cpp
  validate_command.cpp PROPERTIES UNITY_GROUP retrieval)
set_target_properties(foonkb PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
# The C++ runtime linked in: binding libstdc++'s thousands of symbols is a third of a short command.
target_link_options(foonkb PRIVATE -static-libstdc++ -static-libgcc)
foonkb_reuse_precompiled_headers(foonkb FROM foonkb_cli)

# foonkb_helper(<command> LINK <layers...>): foonkb-<command> from <command>_main.cpp and
# <command>_command.cpp, built whenever foonkb is; the command joins helper_names.
set(helper_names "")
function(foonkb_helper command)
  cmake_parse_arguments(PARSE_ARGV 1 HELPER "" "" "LINK")
  add_executable(foonkb-${command} ${command}_main.cpp ${command}_command.cpp)
  target_link_libraries(foonkb-${command} PRIVATE foonkb_cli ${HELPER_LINK} foonkb_warnings)
  set_target_properties(foonkb-${command} PROPERTIES UNITY_BUILD ON)
  foonkb_reuse_precompiled_headers(foonkb-${command} FROM foonkb_cli)
  add_dependencies(foonkb foonkb-${command})
  set(helper_names ${helper_names} ${command} PARENT_SCOPE)
endfunction()
foonkb_helper(plan LINK foonkb_pipeline foonkb_llm foonkb_task foonkb_store foonkb_model)
foonkb_helper(ingest LINK foonkb_pipeline foonkb_video foonkb_perception foonkb_llm foonkb_task foonkb_store foonkb_model)
foonkb_helper(kitchen LINK foonkb_pipeline foonkb_graph foonkb_task foonkb_store foonkb_model)
foonkb_helper(cook LINK foonkb_pipeline foonkb_graph foonkb_task foonkb_store foonkb_model)
foonkb_helper(motion LINK foonkb_pipeline foonkb_motion foonkb_task foonkb_store foonkb_model)
foonkb_helper(robot LINK foonkb_pipeline foonkb_motion foonkb_model)
foonkb_helper(experiment LINK foonkb_pipeline foonkb_llm foonkb_task foonkb_model)

# The bash completion and the man page, build/app/cli/foonkb.bash and foonkb.1, written from the
# command definitions of foonkb and its helpers (cmake/CliDocs.cmake), so they never drift from them.
set(cli_docs ${CMAKE_CURRENT_BINARY_DIR}/foonkb.bash ${CMAKE_CURRENT_BINARY_DIR}/foonkb.1)
list(JOIN helper_names "," helper_list)
list(TRANSFORM helper_names PREPEND foonkb- OUTPUT_VARIABLE helper_targets)
add_custom_command(OUTPUT ${cli_docs}
  COMMAND ${CMAKE_COMMAND} -DFOONKB=$<TARGET_FILE:foonkb> -DHELPERS=${helper_list} -DVERSION=${PROJECT_VERSION}
          -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/CliDocs.cmake
  DEPENDS foonkb ${helper_targets} ${PROJECT_SOURCE_DIR}/cmake/CliDocs.cmake
  COMMENT "Writing the bash completion and the man page from the command definitions" VERBATIM)
add_custom_target(foonkb_cli_docs ALL DEPENDS ${cli_docs})
