# Benchmarks print their figures; they are built but not run by ctest. See RESULTS.md.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  string(REPLACE "bench_" "" stage ${name})
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE gs_${stage} ${GS_ALL_MODULES} gs_testing gs_core)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endforeach()
