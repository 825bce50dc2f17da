# DOT, GraphML, FOON text and JSON, PDDL writers and the browser viewer's page: model values in, the
# graph view inside.
foonkb_layer(foonkb_exporters PUBLIC foonkb_model PRIVATE foonkb_graph)

# The browser viewer (exporters/viewer, docs/viewer.md): its script and the npm libraries it uses
# (package-lock.json pins them) bundled into one file by esbuild and built into the binary. Without
# the packages (`npm ci` in exporters/viewer, which scripts/setup runs) foonkb builds all the same,
# and `foonkb view` says the viewer was not built.
set(viewer_dir ${CMAKE_CURRENT_SOURCE_DIR}/viewer)
set(esbuild ${viewer_dir}/node_modules/.bin/esbuild)
find_program(NODE_EXECUTABLE NAMES node nodejs)
if(NODE_EXECUTABLE AND EXISTS ${esbuild})
  file(GLOB viewer_sources CONFIGURE_DEPENDS ${viewer_dir}/src/*.js)
  set(viewer_script ${PROJECT_BINARY_DIR}/viewer/viewer_script.js)
  add_custom_command(OUTPUT ${viewer_script}
    COMMAND ${esbuild} ${viewer_dir}/src/main.js --bundle --minify --format=iife --target=es2020
            --legal-comments=eof --log-level=warning --outfile=${viewer_script}
    DEPENDS ${viewer_sources} ${viewer_dir}/package-lock.json
    COMMENT "Bundling the browser viewer's script with its libraries (esbuild)" VERBATIM)
  foonkb_embed_texts(foonkb_exporters NAMESPACE foonkb::viewer COMMENT "Embedding the browser viewer"
    INPUTS ${viewer_script} ${viewer_dir}/src/viewer_style.css)
  set_source_files_properties(viewer_page.cpp PROPERTIES COMPILE_DEFINITIONS FOONKB_VIEWER_BUILT)
  set(FOONKB_VIEWER_BUILT ON PARENT_SCOPE)
else()
  message(STATUS "The browser viewer is not built: no node, or no exporters/viewer/node_modules (run npm ci there)")
  set(FOONKB_VIEWER_BUILT OFF PARENT_SCOPE)
endif()
