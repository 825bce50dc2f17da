# foonkb_layer(<target> LINK <libraries...>)
# A layer library from every .cpp in the calling folder, compiled with foonkb_core's precompiled
# header (cmake/FoonkbPrecompiledHeaders.cmake). The target is also linked into foonkb_layers,
# the interface library that the executable, tests and benchmarks use.
add_library(foonkb_layers INTERFACE)

function(foonkb_layer target)
  cmake_parse_arguments(PARSE_ARGV 1 LAYER "" "" "LINK")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_library(${target} STATIC ${sources})
  target_link_libraries(${target} PUBLIC ${LAYER_LINK} PRIVATE foonkb_warnings)
  target_link_libraries(foonkb_layers INTERFACE ${target})
  foonkb_reuse_precompiled_headers(${target} FROM foonkb_core)
endfunction()
