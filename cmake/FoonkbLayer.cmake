# foonkb_layer(<target> [FOLDERS <folders...>] [PUBLIC <libraries...>] [PRIVATE <libraries...>])
# A layer library from every .cpp in the given folders (relative to the calling folder; default
# the calling folder itself), compiled with foonkb_model's precompiled header
# (cmake/FoonkbPrecompiledHeaders.cmake). A layer links only the layers below it: PUBLIC those its
# headers expose, PRIVATE those only its sources use. tests/layers checks the includes match.
function(foonkb_layer target)
  cmake_parse_arguments(PARSE_ARGV 1 LAYER "" "" "FOLDERS;PUBLIC;PRIVATE")
  if(NOT LAYER_FOLDERS)
    set(LAYER_FOLDERS .)
  endif()
  set(patterns)
  foreach(folder IN LISTS LAYER_FOLDERS)
    list(APPEND patterns ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  endforeach()
  file(GLOB sources CONFIGURE_DEPENDS ${patterns})
  add_library(${target} STATIC ${sources})
  target_link_libraries(${target} PUBLIC ${LAYER_PUBLIC} PRIVATE ${LAYER_PRIVATE} foonkb_warnings)
  if(NOT target STREQUAL foonkb_model)
    foonkb_reuse_precompiled_headers(${target} FROM foonkb_model)
  endif()
  if(FOONKB_SANITIZED_REPLAY)  # cmake/FoonkbSanitizedLayers.cmake
    cmake_language(EVAL CODE "cmake_language(DEFER CALL foonkb_sanitized_twin [[${target}]])")
  endif()
endfunction()
