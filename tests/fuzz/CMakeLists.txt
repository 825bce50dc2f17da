# Fuzz targets for the parsers hostile input reaches first (issue 14). With FOONKB_FUZZ=ON and
# clang++ they are libFuzzer binaries, the whole project built with AddressSanitizer and
# UndefinedBehaviorSanitizer (bench/fuzz builds and runs them); otherwise each is built against a
# replay driver, with FOONKB_SANITIZED_REPLAY (on where the compiler links the sanitizers) against
# the layers' sanitized twins. Either way the test suite replays every committed seed
# (tests/fuzz/seeds/<target>), the regression inputs of issue 14 among them.
set(fuzz_targets foon_text foon_json json_reader pattern subtitle environment targets plan kitchen costs motion_library
    lexicon grounding plan_reply targets_reply chat_completion)
set(fuzz_foon_text_libraries foonkb_importers foonkb_exporters)
set(fuzz_foon_json_libraries foonkb_importers)
set(fuzz_json_reader_libraries foonkb_model)
set(fuzz_pattern_libraries foonkb_model)
set(fuzz_subtitle_libraries foonkb_video)
set(fuzz_environment_libraries foonkb_task)
set(fuzz_targets_libraries foonkb_task)
set(fuzz_plan_libraries foonkb_task)
set(fuzz_kitchen_libraries foonkb_graph)
set(fuzz_costs_libraries foonkb_graph)
set(fuzz_motion_library_libraries foonkb_task)
set(fuzz_lexicon_libraries foonkb_model)
set(fuzz_grounding_libraries foonkb_task)
set(fuzz_plan_reply_libraries foonkb_llm)
set(fuzz_targets_reply_libraries foonkb_perception)
set(fuzz_chat_completion_libraries foonkb_llm)

if(NOT FOONKB_FUZZ)
  # The replay driver, compiled once for every target.
  add_library(foonkb_fuzz_replay OBJECT replay_main.cpp)
  target_link_libraries(foonkb_fuzz_replay PRIVATE foonkb_warnings)
  if(FOONKB_SANITIZED_REPLAY)
    target_compile_options(foonkb_fuzz_replay PRIVATE ${FOONKB_SANITIZER_FLAGS})
  endif()
endif()

foreach(name IN LISTS fuzz_targets)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE foonkb_warnings)
  # The shipped data the planner's readers check their input against (shipped_data.h).
  target_compile_definitions(fuzz_${name} PRIVATE FOONKB_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name})
  if(FOONKB_FUZZ)
    target_link_libraries(fuzz_${name} PRIVATE ${fuzz_${name}_libraries})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_test(NAME "fuzz: ${name} replays its seeds under the sanitizers" COMMAND fuzz_${name} -runs=0 ${seeds})
  elseif(FOONKB_SANITIZED_REPLAY)
    # The layers' sanitized twins (cmake/FoonkbSanitizedLayers.cmake): a report ends the replay.
    list(TRANSFORM fuzz_${name}_libraries APPEND _sanitized OUTPUT_VARIABLE sanitized_libraries)
    target_link_libraries(fuzz_${name} PRIVATE foonkb_fuzz_replay ${sanitized_libraries})
    target_compile_options(fuzz_${name} PRIVATE ${FOONKB_SANITIZER_FLAGS})
    add_test(NAME "fuzz: ${name} replays its seeds under the sanitizers" COMMAND fuzz_${name} ${seeds})
    set_tests_properties("fuzz: ${name} replays its seeds under the sanitizers" PROPERTIES
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1")
  else()
    target_link_libraries(fuzz_${name} PRIVATE foonkb_fuzz_replay ${fuzz_${name}_libraries})
    add_test(NAME "fuzz: ${name} replays its seeds" COMMAND fuzz_${name} ${seeds})
  endif()
endforeach()
