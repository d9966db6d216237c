# Command-line, schema, golden and end-to-end tests. They run the built tools as a user would.
find_program(DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(GS_BIN ${CMAKE_BINARY_DIR}/bin)
set(GS_TOOLS gs-polygonize gs-simplify gs-sweep gs-cover gs-assign gs-fly gs-verify gs-render gs-params)

add_test(NAME cli_bad_inputs
         COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_cases.py ${GS_BIN}
                 ${PROJECT_SOURCE_DIR}/tests/bad-inputs/cases.json)
set_tests_properties(cli_bad_inputs PROPERTIES LABELS cli TIMEOUT 600)

file(GLOB map_files ${PROJECT_SOURCE_DIR}/maps/*/map.json ${PROJECT_SOURCE_DIR}/maps/*/mission.json)
add_test(NAME schema_bundled_maps COMMAND ${DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/validate-json ${map_files})
set_tests_properties(schema_bundled_maps PROPERTIES LABELS schema)

# The whole chain on a map: every output validated against its schema and compared with
# tests/golden/<map>/ by meaning. The corridors are small enough for every run.
foreach(map corridor corridor-grooves)
  add_test(NAME pipeline_${map}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/pipeline_test.sh ${PROJECT_SOURCE_DIR} ${GS_BIN}
                   ${CMAKE_BINARY_DIR}/pipeline ${map})
  set_tests_properties(pipeline_${map} PROPERTIES LABELS pipeline TIMEOUT 900 RESOURCE_LOCK pipeline_${map})
endforeach()
