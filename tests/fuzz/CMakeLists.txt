# Fuzz targets for the parsers hostile input reaches first (issue 14). With FOONKB_FUZZ=ON and
# clang++ they are libFuzzer binaries, the whole project built with AddressSanitizer and
# UndefinedBehaviorSanitizer (bench/fuzz builds and runs them); otherwise each is built against a
# replay driver. Either way the test suite replays every committed seed (tests/fuzz/seeds/<target>),
# the regression inputs of issue 14 among them.
set(fuzz_targets foon_text foon_json json_reader pattern subtitle)
set(fuzz_foon_text_libraries foonkb_importers foonkb_exporters)
set(fuzz_foon_json_libraries foonkb_importers)
set(fuzz_json_reader_libraries foonkb_model)
set(fuzz_pattern_libraries foonkb_model)
set(fuzz_subtitle_libraries foonkb_video)

foreach(name IN LISTS fuzz_targets)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${fuzz_${name}_libraries} foonkb_warnings)
  if(FOONKB_FUZZ)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_test(NAME "fuzz: ${name} replays its seeds under the sanitizers"
             COMMAND fuzz_${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name})
  else()
    target_sources(fuzz_${name} PRIVATE replay_main.cpp)
    add_test(NAME "fuzz: ${name} replays its seeds" COMMAND fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name})
  endif()
endforeach()
