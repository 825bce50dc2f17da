# Benchmarks: bench/<name>.cpp -> <name>, each printing one line per figure; flags parsed with CLI11.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS bench_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE foonkb_layers CLI11::CLI11 foonkb_warnings)
  foonkb_reuse_precompiled_headers(${name} FROM foonkb)  # CLI11 and nlohmann/json
  target_compile_definitions(${name} PRIVATE FOONKB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # scripts/, data/
endforeach()
