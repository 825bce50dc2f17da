# Sanitized twins of the layers, for the seed replay of tests/fuzz (issue 14): with
# FOONKB_SANITIZED_REPLAY, every layer <target> made by foonkb_layer gets <target>_sanitized, the
# same sources, definitions, include folders and links (to the twins of the layers it links),
# compiled with AddressSanitizer and UndefinedBehaviorSanitizer, every report fatal. The suite then
# replays every seed through the real readers under the sanitizers with the compiler the build uses
# (GCC ships libasan and libubsan), without clang or a second build tree. The twin is made when
# the layer's folder is done (cmake_language DEFER), so that what the folder adds to the layer after
# foonkb_layer (embedded texts, definitions) is in it too.
include(CheckCXXSourceCompiles)
# -Og: GCC instruments at -O1 in twice the time of a Release compile, at -Og in about as long, and
# the replay is short either way.
set(FOONKB_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -Og)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=address,undefined")
set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=address,undefined)
check_cxx_source_compiles("int main() { return 0; }" FOONKB_SANITIZERS_LINK)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
set(sanitized_replay_default OFF)
if(FOONKB_SANITIZERS_LINK AND NOT FOONKB_FUZZ)  # a FOONKB_FUZZ build is sanitized as a whole
  set(sanitized_replay_default ON)
endif()
option(FOONKB_SANITIZED_REPLAY "Replay the fuzz seeds through layers built with ASan and UBSan (tests/fuzz)"
       ${sanitized_replay_default})

# foonkb_sanitized_twin(<layer>): <layer>_sanitized, as described above.
function(foonkb_sanitized_twin layer)
  set(twin ${layer}_sanitized)
  get_target_property(sources ${layer} SOURCES)
  add_library(${twin} STATIC EXCLUDE_FROM_ALL ${sources})
  foreach(property INCLUDE_DIRECTORIES COMPILE_DEFINITIONS COMPILE_OPTIONS INTERFACE_INCLUDE_DIRECTORIES
                   INTERFACE_SYSTEM_INCLUDE_DIRECTORIES INTERFACE_COMPILE_DEFINITIONS)
    get_target_property(value ${layer} ${property})
    if(value)
      set_property(TARGET ${twin} PROPERTY ${property} "${value}")
    endif()
  endforeach()
  foreach(property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(libraries ${layer} ${property})
    if(NOT libraries)
      continue()
    endif()
    set(twinned)
    foreach(library IN LISTS libraries)
      # A layer below has its twin already: its folder came first.
      set(name "${library}")
      set(link_only OFF)
      if(name MATCHES "^\\$<LINK_ONLY:(.+)>$")
        set(name "${CMAKE_MATCH_1}")
        set(link_only ON)
      endif()
      if(TARGET ${name}_sanitized)
        set(name ${name}_sanitized)
      endif()
      if(link_only)
        set(name "$<LINK_ONLY:${name}>")
      endif()
      list(APPEND twinned "${name}")
    endforeach()
    set_property(TARGET ${twin} PROPERTY ${property} "${twinned}")
  endforeach()
  target_compile_options(${twin} PRIVATE ${FOONKB_SANITIZER_FLAGS})
  # Unity sources: the twin is for the replay alone (the layer itself checks each file on its own),
  # and parsing the headers again for every file is half of a sanitized compile.
  # (GCC takes a unity source's included files for headers: -Wsubobject-linkage would flag their
  # classes built on anonymous-namespace types.)
  set_target_properties(${twin} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  target_compile_options(${twin} PRIVATE -Wno-subobject-linkage)
  target_link_options(${twin} INTERFACE -fsanitize=address,undefined)
  # The precompiled header is built anew with the sanitizer flags, once, by the model's twin.
  get_target_property(reuse ${layer} PRECOMPILE_HEADERS_REUSE_FROM)
  get_target_property(headers ${layer} PRECOMPILE_HEADERS)
  if(reuse)
    target_precompile_headers(${twin} REUSE_FROM ${reuse}_sanitized)
  elseif(headers)
    target_precompile_headers(${twin} PRIVATE ${headers})
  endif()
endfunction()
