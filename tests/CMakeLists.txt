find_package(GTest REQUIRED)

# Shared test helpers: synthetic data generators and paths to the bundled data.
file(GLOB testing_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/testing/*.cpp)
add_library(gs_testing STATIC ${testing_sources})
target_include_directories(gs_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gs_testing PUBLIC gs_core GTest::gtest)
target_compile_definitions(gs_testing PUBLIC GS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GS_BINARY_DIR="${CMAKE_BINARY_DIR}")
include(GoogleTest)

# tests/unit/<module>/*.cpp → one GoogleTest executable per module.
file(GLOB unit_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(dir ${unit_dirs})
  if(IS_DIRECTORY ${dir})
    get_filename_component(module ${dir} NAME)
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(sources)
      add_executable(test_${module} ${sources})
      # A test may build its fixtures with any module (the simplify tests polygonize Freiburg);
      # only the library code keeps stages apart.
      target_link_libraries(test_${module} PRIVATE gs_${module} ${GS_ALL_MODULES} gs_testing GTest::gtest_main)
      target_compile_definitions(test_${module} PRIVATE
        GS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GS_BINARY_DIR="${CMAKE_BINARY_DIR}")
      gtest_discover_tests(test_${module} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
    endif()
  endif()
endforeach()

if(GS_BENCH)
  add_subdirectory(bench)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()

# The seeded generator of the bundled maps (scripts/generate-maps runs it).
add_executable(gs-make-maps ${PROJECT_SOURCE_DIR}/scripts/mapgen/make_maps.cpp)
target_link_libraries(gs-make-maps PRIVATE opencv_core opencv_imgcodecs)
set_target_properties(gs-make-maps PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The seeded generator of maps unlike the bundled ones (tests/cli/terrains_test.sh).
add_executable(gs-make-terrain ${PROJECT_SOURCE_DIR}/scripts/mapgen/make_terrain.cpp)
target_link_libraries(gs-make-terrain PRIVATE opencv_core opencv_imgcodecs)
set_target_properties(gs-make-terrain PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Elevation data as users bring it, from a generated map: GeoTIFF DSMs with NoData, in degrees,
# as a palette (tests/cli/real_dsm_test.sh).
add_executable(gs-make-dsm-case ${CMAKE_CURRENT_SOURCE_DIR}/cli/make_dsm_case.cpp)
target_link_libraries(gs-make-dsm-case PRIVATE gs_testing)
set_target_properties(gs-make-dsm-case PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
