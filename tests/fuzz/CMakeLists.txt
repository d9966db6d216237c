# libFuzzer harnesses, one per reader of user input (built only with -DGS_FUZZ=ON and clang).
# Each fuzz_<name>.cpp becomes build-fuzz/fuzz/fuzz_<name>; `scripts/fuzz` builds the target
# gs_fuzz (the harnesses and the seed maker, not the whole project) and runs them.
file(GLOB harness_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
add_custom_target(gs_fuzz)
foreach(src ${harness_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} input_file.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # testing/read_rasters.h
  target_link_libraries(${name} PRIVATE gs_core)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  add_dependencies(gs_fuzz ${name})
endforeach()

# Writes the raster seeds (small crops of the bundled maps in the PNG and GeoTIFF variants the
# readers accept); scripts/fuzz-seeds runs it.
add_executable(fuzz-make-raster-seeds make_raster_seeds.cpp)
target_link_libraries(fuzz-make-raster-seeds PRIVATE gs_core)
set_target_properties(fuzz-make-raster-seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
add_dependencies(gs_fuzz fuzz-make-raster-seeds)
