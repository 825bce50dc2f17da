cmake_minimum_required(VERSION 3.22)
project(foonkb VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Warnings are errors on the project's own code only (third-party headers come in as SYSTEM).
add_library(foonkb_warnings INTERFACE)
# Aggregates are initialised partly on purpose (defaults in the struct), so that warning is off.
# GCC 12 reports -Wrestrict on plain std::string concatenation at -O2 (GCC bug 105329), a false positive.
target_compile_options(foonkb_warnings INTERFACE -Wall -Wextra -Werror -Wno-missing-field-initializers
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

# Fuzzing (tests/fuzz, bench/fuzz): every target built with the sanitizers libFuzzer needs.
option(FOONKB_FUZZ "Build tests/fuzz as libFuzzer targets, everything with ASan and UBSan (needs clang++)" OFF)
if(FOONKB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FOONKB_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(SQLite3 REQUIRED)
# foonkb_sqlite: SQLite linked statically when the archive is there (Debian's libsqlite3-dev ships
# it): a command then spends no start-up time relocating and binding the shared library.
add_library(foonkb_sqlite INTERFACE)
find_library(SQLITE3_ARCHIVE NAMES libsqlite3.a)
if(SQLITE3_ARCHIVE)
  target_link_libraries(foonkb_sqlite INTERFACE ${SQLITE3_ARCHIVE} m)
  target_include_directories(foonkb_sqlite SYSTEM INTERFACE ${SQLite3_INCLUDE_DIRS})
else()
  target_link_libraries(foonkb_sqlite INTERFACE SQLite::SQLite3)
endif()
# foonkb_libpq: the PostgreSQL client library, for `--db postgresql://...` (src/store/postgresql.h).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBPQ REQUIRED IMPORTED_TARGET libpq)
add_library(foonkb_libpq INTERFACE)
target_link_libraries(foonkb_libpq INTERFACE PkgConfig::LIBPQ)
# foonkb_libpq_headers: libpq's declarations only, for the store, which loads the library when it
# first opens a PostgreSQL database (src/store/libpq.h): a command that does not starts without it.
add_library(foonkb_libpq_headers INTERFACE)
target_include_directories(foonkb_libpq_headers SYSTEM INTERFACE ${LIBPQ_INCLUDE_DIRS})
include(CheckSymbolExists)
check_symbol_exists(dlopen dlfcn.h FOONKB_LIBC_HAS_DLOPEN)
if(NOT FOONKB_LIBC_HAS_DLOPEN)
  target_link_libraries(foonkb_libpq_headers INTERFACE ${CMAKE_DL_LIBS})
endif()
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS graph filesystem system)

# Every header is included from the project root: "src/model/foon.h", "importers/foon_text.h", ...
include_directories(${PROJECT_SOURCE_DIR})
include(cmake/FoonkbPrecompiledHeaders.cmake)
include(cmake/FoonkbLayer.cmake)
include(cmake/FoonkbEmbed.cmake)
include(cmake/FoonkbSanitizedLayers.cmake)

add_subdirectory(src)          # core: model, store, graph (knows no layer above it)
add_subdirectory(importers)
add_subdirectory(exporters)
add_subdirectory(planner)
add_subdirectory(app)          # the application: pipeline library and the foonkb executable

include(CTest)
if(BUILD_TESTING)
  find_package(Catch2 2.13 REQUIRED)
  include(Catch)
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
