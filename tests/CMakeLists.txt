# One Catch2 executable per area: tests/<area>_*_test.cpp -> foonkb_<area>_tests.
# Tests find the binary, the source tree and a scratch folder through these definitions;
# the FOON corpus comes at run time from $FOON_CORPUS_DIR (tests that need it skip without it, and fail under CI=true).
set(areas core store postgres import graph export cli task llm perception motion video pipeline view)

# Where tests find the binary, the source tree and their scratch folder.
add_library(foonkb_test_paths INTERFACE)
target_compile_definitions(foonkb_test_paths INTERFACE
  FOONKB_BINARY="$<TARGET_FILE:foonkb>"
  FOONKB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FOONKB_TEST_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch"
  FOONKB_TEST_POSTGRES="${CMAKE_CURRENT_BINARY_DIR}/postgres-server")

# Test sources are fixtures and assertions: -O1 compiles them in about half the time of Release's
# -O3 and runs them as fast. The libraries under test keep the build's own flags. The support
# library and every area use the same level, since they share one precompiled header.
set(test_optimization $<$<CONFIG:Release>:-O1>)

# A test that cannot run (tests/support/skip.h) exits with this code, which CTest reports as skipped.
set(test_skip_exit_code 77)

# Test support every area uses (skipping, the FOON corpus, project files, scratch folders, files,
# running commands, database dumps, small universes, an s-expression reader, the README's session),
# linked to the core only.
set(core_support_sources skip.cpp corpus.cpp project_files.cpp scratch.cpp files.cpp commands.cpp database_dump.cpp
    universes.cpp postgres.cpp s_expressions.cpp pddl_reader.cpp readme_session.cpp)
list(TRANSFORM core_support_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/support/)
add_library(foonkb_test_core_support STATIC ${core_support_sources})
target_link_libraries(foonkb_test_core_support PUBLIC foonkb_model foonkb_graph foonkb_sqlite foonkb_test_paths Catch2::Catch2 PRIVATE foonkb_libpq foonkb_warnings)
# On skip.cpp alone: a definition of the whole target would be baked into the shared precompiled header.
set_source_files_properties(support/skip.cpp PROPERTIES COMPILE_DEFINITIONS FOONKB_TEST_SKIP_EXIT_CODE=${test_skip_exit_code})
target_compile_options(foonkb_test_core_support PRIVATE ${test_optimization})
# Catch2 and nlohmann/json, precompiled once for every test area.
foonkb_precompile_headers(foonkb_test_core_support <catch2/catch.hpp>)

# Test support of the planner areas (the sample kitchen, loopback OpenAI server, video fixtures).
file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
list(REMOVE_ITEM support_sources ${core_support_sources})
add_library(foonkb_test_support STATIC ${support_sources})
target_link_libraries(foonkb_test_support PUBLIC foonkb_task foonkb_llm foonkb_test_core_support PRIVATE foonkb_warnings)
target_compile_options(foonkb_test_support PRIVATE ${test_optimization})
foonkb_reuse_precompiled_headers(foonkb_test_support FROM foonkb_test_core_support)

# The knowledge-base areas use only the core support; the planner areas also the planner fixtures.
set(core_areas core store postgres import graph export cli)

# The layers each area tests, and nothing else (tests/layers checks the includes).
set(core_layers foonkb_model)
set(store_layers foonkb_store foonkb_importers)
set(postgres_layers foonkb_store foonkb_importers foonkb_libpq)  # the store on both backends, the server's tables
set(import_layers foonkb_importers foonkb_store)
set(graph_layers foonkb_graph foonkb_importers foonkb_store)
set(export_layers foonkb_exporters foonkb_importers foonkb_store Boost::graph)  # reads GraphML back
set(cli_layers foonkb_model foonkb_sqlite)  # runs the binary; checks the database it writes
set(task_layers foonkb_task foonkb_importers foonkb_sqlite)  # recipes to ground; the database the binary writes
set(llm_layers foonkb_llm foonkb_task foonkb_sqlite)  # and the database the binary writes
set(perception_layers foonkb_perception foonkb_video foonkb_llm foonkb_task foonkb_importers foonkb_store)  # the corpus as a universe
set(motion_layers foonkb_motion foonkb_task)
set(video_layers foonkb_video foonkb_task foonkb_store)
set(pipeline_layers foonkb_pipeline foonkb_task foonkb_store)
set(view_layers foonkb_motion)  # the arms' kinematics the page must agree with

foreach(area IN LISTS areas)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}_*_test.cpp)
  if(NOT sources)
    continue()
  endif()
  add_executable(foonkb_${area}_tests ${sources})
  target_link_libraries(foonkb_${area}_tests PRIVATE ${${area}_layers} foonkb_test_core_support)
  if(NOT area IN_LIST core_areas)
    target_link_libraries(foonkb_${area}_tests PRIVATE foonkb_test_support)
  endif()
  target_link_libraries(foonkb_${area}_tests PRIVATE Catch2::Catch2WithMain foonkb_warnings)
  if(area STREQUAL postgres)
    target_sources(foonkb_${area}_tests PRIVATE postgres/universe_description.cpp)
  endif()
  target_compile_options(foonkb_${area}_tests PRIVATE ${test_optimization})
  foonkb_reuse_precompiled_headers(foonkb_${area}_tests FROM foonkb_test_core_support)
  add_dependencies(foonkb_${area}_tests foonkb foonkb_cli_docs)
  set(fixture)
  if(area STREQUAL postgres)
    set(fixture FIXTURES_REQUIRED postgres)
  endif()
  catch_discover_tests(foonkb_${area}_tests
    TEST_PREFIX "${area}: "
    EXTRA_ARGS --warn NoTests  # a test whose name no longer matches fails instead of passing empty
    PROPERTIES ENVIRONMENT "OMP_THREAD_LIMIT=1" SKIP_RETURN_CODE ${test_skip_exit_code} ${fixture})
endforeach()

# The PostgreSQL tests' private server (tests/postgres/server, tests/support/postgres.h): started
# once before them and stopped after them, also when they fail.
set(postgres_server ${PROJECT_SOURCE_DIR}/tests/postgres/server)
add_test(NAME "postgres: the test server starts" COMMAND ${postgres_server} start ${CMAKE_CURRENT_BINARY_DIR}/postgres-server)
add_test(NAME "postgres: the test server stops" COMMAND ${postgres_server} stop ${CMAKE_CURRENT_BINARY_DIR}/postgres-server)
set_tests_properties("postgres: the test server starts" PROPERTIES FIXTURES_SETUP postgres SKIP_RETURN_CODE ${test_skip_exit_code})
set_tests_properties("postgres: the test server stops" PROPERTIES FIXTURES_CLEANUP postgres)

# The layers: every #include "..." between folders must be an edge of tests/layers/allowed_edges.txt.
add_executable(foonkb_layer_check layers/layer_check.cpp)
target_link_libraries(foonkb_layer_check PRIVATE foonkb_warnings)
add_test(NAME "layers: every include between folders is an allowed edge"
  COMMAND foonkb_layer_check ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/layers/allowed_edges.txt)

# Fuzz targets (tests/fuzz): replayed over their seeds here, libFuzzer targets with FOONKB_FUZZ=ON.
add_subdirectory(fuzz)
