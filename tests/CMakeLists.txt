# One Catch2 executable per area: tests/<area>_*_test.cpp -> foonkb_<area>_tests.
# Tests find the binary, the source tree and a scratch folder through these definitions;
# the FOON corpus comes at run time from $FOON_CORPUS_DIR (tests that need it skip without it).
set(areas core store import graph export cli task llm perception motion video pipeline)

# Where tests find the binary, the source tree and their scratch folder.
add_library(foonkb_test_paths INTERFACE)
target_compile_definitions(foonkb_test_paths INTERFACE
  FOONKB_BINARY="$<TARGET_FILE:foonkb>"
  FOONKB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FOONKB_TEST_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch")

# Test sources are fixtures and assertions: -O1 compiles them in about half the time of Release's
# -O3 and runs them as fast. The libraries under test keep the build's own flags. The support
# library and every area use the same level, since they share one precompiled header.
set(test_optimization $<$<CONFIG:Release>:-O1>)

# Shared test support (loopback OpenAI server, video fixtures), compiled once for the planner areas.
file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(foonkb_test_support STATIC ${support_sources})
target_link_libraries(foonkb_test_support PUBLIC foonkb_layers foonkb_test_paths Catch2::Catch2 PRIVATE foonkb_warnings)
target_compile_options(foonkb_test_support PRIVATE ${test_optimization})
# Catch2 and nlohmann/json, precompiled once for every test area.
foonkb_precompile_headers(foonkb_test_support <catch2/catch.hpp>)

# The knowledge-base areas link only the core and its readers and writers, not the planner layers.
set(core_areas core store import graph export cli)

foreach(area IN LISTS areas)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}_*_test.cpp)
  if(NOT sources)
    continue()
  endif()
  add_executable(foonkb_${area}_tests ${sources})
  if(area IN_LIST core_areas)
    target_link_libraries(foonkb_${area}_tests PRIVATE foonkb_core foonkb_importers foonkb_exporters foonkb_test_paths)
  else()
    target_link_libraries(foonkb_${area}_tests PRIVATE foonkb_test_support)
  endif()
  if(area STREQUAL pipeline)
    target_link_libraries(foonkb_${area}_tests PRIVATE foonkb_pipeline)
  endif()
  target_link_libraries(foonkb_${area}_tests PRIVATE Catch2::Catch2WithMain foonkb_warnings)
  target_compile_options(foonkb_${area}_tests PRIVATE ${test_optimization})
  foonkb_reuse_precompiled_headers(foonkb_${area}_tests FROM foonkb_test_support)
  add_dependencies(foonkb_${area}_tests foonkb)
  catch_discover_tests(foonkb_${area}_tests
    TEST_PREFIX "${area}: "
    EXTRA_ARGS --warn NoTests  # a test whose name no longer matches fails instead of passing empty
    PROPERTIES ENVIRONMENT "OMP_THREAD_LIMIT=1")
endforeach()
