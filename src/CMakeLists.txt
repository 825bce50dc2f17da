# The core library: model values and identity, the SQLite store, the Boost.Graph view.
file(GLOB query_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/queries/*.sql)
set(sql_files ${PROJECT_SOURCE_DIR}/schema.sql ${query_files})
set(embedded_sql ${CMAKE_CURRENT_BINARY_DIR}/embedded_sql.cpp)
add_custom_command(
  OUTPUT ${embedded_sql}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded_sql} -DNAMESPACE=foonkb::sql
          "-DINPUTS=${sql_files}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${sql_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding schema.sql and queries/*.sql"
  VERBATIM)

file(GLOB core_sources CONFIGURE_DEPENDS model/*.cpp store/*.cpp graph/*.cpp)
add_library(foonkb_core STATIC ${core_sources} ${embedded_sql})
target_link_libraries(foonkb_core
  PUBLIC SQLite::SQLite3 nlohmann_json::nlohmann_json Boost::graph
  PRIVATE foonkb_warnings)
target_link_libraries(foonkb_layers INTERFACE foonkb_core)
