# Command-line, schema, golden and end-to-end tests. They run the built tools as a user would.
find_program(DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(GS_BIN ${CMAKE_BINARY_DIR}/bin)
set(GS_TOOLS gs-polygonize gs-simplify gs-sweep gs-cover gs-assign gs-certify gs-fly gs-verify gs-render gs-export gs-params)

add_test(NAME cli_bad_inputs
         COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_cases.py ${GS_BIN}
                 ${PROJECT_SOURCE_DIR}/tests/bad-inputs/cases.json)
set_tests_properties(cli_bad_inputs PROPERTIES LABELS "cli;bad-inputs" TIMEOUT 600)

# The move to metres (gs-map/2, gs-mission/2): old files refused, scripts/upgrade-map converts
# them exactly; gs-params --map-files for the make's dependencies.
add_test(NAME cli_upgrade_map
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/upgrade_map_test.sh ${PROJECT_SOURCE_DIR} ${GS_BIN}
                 ${CMAKE_BINARY_DIR}/upgrade-map)
set_tests_properties(cli_upgrade_map PROPERTIES LABELS cli)

file(GLOB map_files ${PROJECT_SOURCE_DIR}/maps/*/map.json ${PROJECT_SOURCE_DIR}/maps/*/mission.json)
add_test(NAME schema_bundled_maps COMMAND ${DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/validate-json ${map_files})
set_tests_properties(schema_bundled_maps PROPERTIES LABELS schema)

# The maps the full pipeline test below does not cover (Freiburg has no golden files: it is
# validated only) through the stages listed in tests/golden/FILES, compared with tests/golden/<map>/.
foreach(map freiburg)
  add_test(NAME golden_${map}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/golden_test.sh ${PROJECT_SOURCE_DIR} ${GS_BIN}
                   ${CMAKE_BINARY_DIR}/golden ${map})
  set_tests_properties(golden_${map} PROPERTIES LABELS golden TIMEOUT 900)
endforeach()

# The whole chain on the corridors and town: every output validated against its schema, the guarantee
# verified by replay, every stage compared with tests/golden/<map>/.
foreach(map corridor corridor-grooves town)
  add_test(NAME pipeline_${map}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/pipeline_test.sh ${PROJECT_SOURCE_DIR} ${GS_BIN}
                   ${CMAKE_BINARY_DIR}/pipeline ${map})
  set_tests_properties(pipeline_${map} PROPERTIES LABELS pipeline TIMEOUT 900 FIXTURES_SETUP pipeline_${map})
endforeach()

# Town with its split events in parallel (docs/sweep.md, "Parallel splits"): certified, verified, and
# shorter than the sequential plan of the pipeline test. The budget is one point of the team/time
# trade-off in docs/RESULTS.md. Labelled like the variants: the sanitizer run leaves it out (it
# runs the same code as the pipeline tests on other steps).
add_test(NAME pipeline_town_parallel
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/parallel_test.sh ${PROJECT_SOURCE_DIR} ${GS_BIN}
                 ${CMAKE_BINARY_DIR}/pipeline town 8)
set_tests_properties(pipeline_town_parallel PROPERTIES LABELS "pipeline;variants" TIMEOUT 900
                     FIXTURES_REQUIRED pipeline_town)

# The same plans flown at other speeds and accelerations: each flight verified, and the protocol's
# tolerance kept (a certified plan holds whatever the timing; docs/certificate.md).
foreach(map corridor corridor-grooves town)
  add_test(NAME variants_${map}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/variants_test.sh ${PROJECT_SOURCE_DIR} ${GS_BIN}
                   ${CMAKE_BINARY_DIR}/pipeline ${CMAKE_BINARY_DIR}/variants ${map})
  # Labelled variants: the sanitizer run of scripts/test leaves them out (they run gs-fly and gs-verify,
  # which the pipeline tests already run under the sanitizers; town's variants alone took 277 s there).
  set_tests_properties(variants_${map} PROPERTIES LABELS "pipeline;variants" TIMEOUT 1200 FIXTURES_REQUIRED pipeline_${map})
endforeach()

# The verifier's failure is still real: the corridor's certified plan without one UAV is refused
# by gs-certify and by gs-verify.
add_test(NAME pipeline_missing_uav_fails
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/missing_uav_test.sh ${PROJECT_SOURCE_DIR} ${GS_BIN}
                 ${CMAKE_BINARY_DIR}/pipeline ${CMAKE_BINARY_DIR}/missing-uav corridor)
set_tests_properties(pipeline_missing_uav_fails PROPERTIES LABELS pipeline FIXTURES_REQUIRED pipeline_corridor)

# A plan the certificate refuses fails Makefile.pipeline's `all`, after the flight, the replay, the
# pictures and the export are written; CERTIFY=report accepts it (refused_plan_test.sh).
add_test(NAME pipeline_refused_plan_fails
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/refused_plan_test.sh ${PROJECT_SOURCE_DIR} ${GS_BIN}
                 ${CMAKE_BINARY_DIR}/pipeline ${CMAKE_BINARY_DIR}/refused-plan corridor)
set_tests_properties(pipeline_refused_plan_fails PROPERTIES LABELS pipeline FIXTURES_REQUIRED pipeline_corridor)

# Maps the planner was not tuned on: 21 seeds of gs-make-terrain (city, forest, terraces; at
# 0.15 m per cell and at 1–2 m), each planned, certified and flown; a certified plan must verify at
# three speeds and a plan that does not verify must not be certified (terrains_test.sh). Labelled
# terrains: the sanitizer run of scripts/test leaves them out, like the flight variants.
# A seed written N+ must be certified: its plan is (docs/certificate.md's table), and a change that
# loses one weakens the proof there.
foreach(case "city;0.15;1+;2+;3+;4+" "city;1.5;5+;6+;7+" "forest;0.15;1+;2+;3+;4" "forest;2;5+;6;7"
             "terraces;0.15;1+;2+;3+;4+" "terraces;1;5+;6+;7+")
  list(GET case 0 kind)
  list(GET case 1 res)
  list(SUBLIST case 2 -1 seeds)
  add_test(NAME terrains_${kind}_${res}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/terrains_test.sh ${PROJECT_SOURCE_DIR} ${GS_BIN}
                   ${CMAKE_BINARY_DIR}/terrains ${kind} ${res} ${seeds})
  set_tests_properties(terrains_${kind}_${res} PROPERTIES LABELS "pipeline;terrains" TIMEOUT 1800)
endforeach()

# Freiburg's plan flown again at the two timings that broke an earlier plan (0.5 m/s, where the
# issue saw a gap open at t = 6629 s, and 4 m/s², where the UAVs overshot the protocol's
# tolerance): verified and within the limits. Its plan is certified (pipeline_freiburg requires
# it), so these two flights check the certificate's claim at two timings; the other three variants
# were flown once and are in docs/RESULTS.md (each takes minutes here). Labelled full-size, like
# Freiburg's pipeline.
add_test(NAME variants_freiburg
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/variants_test.sh ${PROJECT_SOURCE_DIR} ${GS_BIN}
                 ${CMAKE_BINARY_DIR}/pipeline ${CMAKE_BINARY_DIR}/variants freiburg --max-speed=0.5
                 --max-acceleration=4)
set_tests_properties(variants_freiburg PROPERTIES LABELS "pipeline;variants;full-size" TIMEOUT 1800
                     FIXTURES_REQUIRED pipeline_freiburg)

# A map whose sweep lines jump (a discontinuity of the geodesics): blended across, certified and
# verified (sweep_jump_test.sh). Labelled terrains, like the seeded maps it comes from.
add_test(NAME sweep_jump_forest_1m
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/sweep_jump_test.sh ${PROJECT_SOURCE_DIR} ${GS_BIN}
                 ${CMAKE_BINARY_DIR}/sweep-jump)
set_tests_properties(sweep_jump_forest_1m PROPERTIES LABELS "pipeline;terrains" TIMEOUT 1200)

# The whole chain on Freiburg, the real map: outputs validated, the guarantee verified by replay of
# the flight log. No golden files (the data is not bundled). Labelled full-size: the sanitizer run
# of scripts/test leaves it out (it would take most of the CI's time there).
# Real elevation data: GeoTIFF DSMs of a generated city with a NoData corner, in degrees and as a
# palette (refused with the exact line), the mission in metres: planned, certified and verified at
# 1.5 m and at 2 m per cell (at 2 m the passes' cover left cells behind and its plan failed the
# replay, before gs-cover held the discrete invariant; real_dsm_test.sh also checks that a plan the
# replay fails keeps its evidence and is not certified).
foreach(case "1.5;verified" "2;verified")
  list(GET case 0 res)
  list(GET case 1 expect)
  add_test(NAME real_dsm_${res}m
           COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/real_dsm_test.sh ${PROJECT_SOURCE_DIR} ${GS_BIN}
                   ${CMAKE_BINARY_DIR}/real-dsm-${res} city ${res} 6 ${expect})
  set_tests_properties(real_dsm_${res}m PROPERTIES LABELS "pipeline;real-data" TIMEOUT 900)
endforeach()

add_test(NAME pipeline_freiburg
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/pipeline_test.sh ${PROJECT_SOURCE_DIR} ${GS_BIN}
                 ${CMAKE_BINARY_DIR}/pipeline freiburg --no-golden)
set_tests_properties(pipeline_freiburg PROPERTIES LABELS "pipeline;full-size" TIMEOUT 1800 FIXTURES_SETUP pipeline_freiburg)

# The corridor's mission report in headless Chromium (report_browser_test.py): the slider moved
# with mouse and keys, no script error, every UAV drawn where the plan and the flight put it.
# Labelled browser: it needs Debian's chromium (scripts/setup --browser; skipped without it unless
# GS_REQUIRE_BROWSER=1, which scripts/test sets), and the sanitizer run leaves it out (the page is
# the same bytes as the plain build's; Chromium itself is not what is tested there).
add_test(NAME browser_report_corridor
         COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.py ${CMAKE_BINARY_DIR}/pipeline/corridor)
set_tests_properties(browser_report_corridor PROPERTIES LABELS "browser" TIMEOUT 120 SKIP_RETURN_CODE 77
                     FIXTURES_REQUIRED pipeline_corridor)

# The 2.5D effect of the paper's Fig. 4 on the outputs the pipeline tests just made: with
# identical parameters the grooves hide cells from the line's own poses, so corridor-grooves needs
# more UAVs than corridor.
add_test(NAME pipeline_fig4_grooves_need_more_uavs
         COMMAND ${DEBIAN_PYTHON} -c "import json,sys; a,b=(json.load(open(f))['team_size'] for f in sys.argv[1:3]); print('corridor', a, 'corridor-grooves', b); sys.exit(0 if b > a else 1)"
                 ${CMAKE_BINARY_DIR}/pipeline/corridor/poses.json ${CMAKE_BINARY_DIR}/pipeline/corridor-grooves/poses.json)
set_tests_properties(pipeline_fig4_grooves_need_more_uavs PROPERTIES LABELS pipeline
                     FIXTURES_REQUIRED "pipeline_corridor;pipeline_corridor-grooves")

# Stopping a tool (SIGINT, SIGTERM, SIGKILL) leaves the old output or the complete new one, and
# Makefile.pipeline resumes after a kill to the same bytes as an uninterrupted run.
add_test(NAME cli_interrupt
         COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_test.py ${PROJECT_SOURCE_DIR} ${GS_BIN}
                 ${CMAKE_BINARY_DIR}/interrupt)
set_tests_properties(cli_interrupt PROPERTIES LABELS "cli;interrupt" TIMEOUT 600)

# The corridor chain three times, with --threads 1 and 2: every output byte-identical.
add_test(NAME cli_determinism
         COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/determinism_test.py ${PROJECT_SOURCE_DIR} ${GS_BIN}
                 ${CMAKE_BINARY_DIR}/determinism)
set_tests_properties(cli_determinism PROPERTIES LABELS "cli;determinism" TIMEOUT 600)

# Changing a mission parameter reruns exactly its first user and the stages after it; touching
# the mission file or changing a key no stage reads reruns nothing.
add_test(NAME cli_incremental
         COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/incremental_test.py ${PROJECT_SOURCE_DIR} ${GS_BIN}
                 ${CMAKE_BINARY_DIR}/incremental)
set_tests_properties(cli_incremental PROPERTIES LABELS "cli;incremental" TIMEOUT 600)

# gs-export's files of each pipeline run, read back as QGIS and QGroundControl would (GDAL/OGR, no
# export library): GeoPackage and GeoJSON over free.tif, one .plan and .waypoints per UAV decoded
# onto the plan within 1 cm.
add_executable(test_export_outputs export_outputs_test.cpp)
target_link_libraries(test_export_outputs PRIVATE gs_testing GTest::gtest_main)
foreach(map corridor corridor-grooves town freiburg)
  add_test(NAME export_${map} COMMAND test_export_outputs)
  set_tests_properties(export_${map} PROPERTIES
                       ENVIRONMENT "GS_EXPORT_OUT=${CMAKE_BINARY_DIR}/pipeline/${map};GS_EXPORT_NAME=${map}"
                       FIXTURES_REQUIRED pipeline_${map} LABELS "pipeline;export")
endforeach()
set_tests_properties(export_freiburg PROPERTIES LABELS "pipeline;export;full-size")

# gs-render's files of each pipeline run, read as a viewer would (render_outputs_test.py): SVGs
# parse as XML with one colour per UAV, flight.mp4 opens in ffprobe with the frames of its pace,
# is smaller than flight.gif and is encoded again to the same bytes.
foreach(map corridor freiburg)
  add_test(NAME render_outputs_${map}
           COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/render_outputs_test.py ${PROJECT_SOURCE_DIR} ${GS_BIN}
                   ${CMAKE_BINARY_DIR}/pipeline/${map} ${map} ${CMAKE_BINARY_DIR}/render-outputs/${map})
  set_tests_properties(render_outputs_${map} PROPERTIES FIXTURES_REQUIRED pipeline_${map} LABELS "pipeline;render"
                       TIMEOUT 900)
endforeach()
set_tests_properties(render_outputs_freiburg PROPERTIES LABELS "pipeline;render;full-size")

# --version (commit and library versions), --help (defaults and units), progress on a terminal
# (through a pseudo-terminal), in plain lines and not with --quiet, outputs the same either way.
add_test(NAME cli_progress_help_version
         COMMAND ${DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/progress_help_version_test.py ${GS_BIN}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/progress)
set_tests_properties(cli_progress_help_version PROPERTIES LABELS cli TIMEOUT 600)
