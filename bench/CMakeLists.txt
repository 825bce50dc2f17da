# Benchmarks: bench/<name>.cpp -> <name>, each printing one line per figure; flags parsed with CLI11.
# Each links the layers it measures, and nothing else.
set(cook_bench_layers foonkb_pipeline foonkb_motion foonkb_graph foonkb_importers foonkb_task foonkb_store)
set(import_bench_layers foonkb_importers foonkb_store)
set(motion_bench_layers foonkb_motion foonkb_task foonkb_store)
set(plan_bench_layers foonkb_pipeline foonkb_llm foonkb_task)
set(retrieval_bench_layers foonkb_graph foonkb_importers foonkb_store)
set(store_ceiling_layers foonkb_store)
set(store_backends_bench_layers foonkb_graph foonkb_importers foonkb_store foonkb_libpq)  # creates its PostgreSQL databases
set(video_bench_layers foonkb_video)
set(ingest_bench_layers foonkb_perception foonkb_video foonkb_task)

file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source IN LISTS bench_sources)
  get_filename_component(name ${source} NAME_WE)
  if(NOT DEFINED ${name}_layers)
    message(FATAL_ERROR "bench/${name}.cpp: list the layers it links as ${name}_layers in bench/CMakeLists.txt")
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${${name}_layers} CLI11::CLI11 foonkb_warnings)
  foonkb_reuse_precompiled_headers(${name} FROM foonkb_cli)  # CLI11 and nlohmann/json
  target_compile_definitions(${name} PRIVATE FOONKB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # scripts/, data/
endforeach()
