# One static library per module, built from every .cpp in its folder. Modules and their allowed
# dependencies are listed in lib/README.md; a stage never links another stage.
function(gs_add_module name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(sources)
    add_library(gs_${name} STATIC ${sources})
    target_include_directories(gs_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(gs_${name} PUBLIC ${ARG_DEPS})
  else()  # a module still being written: headers only
    add_library(gs_${name} INTERFACE)
    target_include_directories(gs_${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(gs_${name} INTERFACE ${ARG_DEPS})
  endif()
endfunction()

configure_file(core/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/version.h @ONLY)

gs_add_module(core DEPS CGAL::CGAL Eigen3::Eigen nlohmann_json::nlohmann_json CLI11::CLI11
              GDAL::GDAL opencv_core opencv_imgproc opencv_imgcodecs Threads::Threads)
target_include_directories(gs_core PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
# The git commit --version shows (never an output: golden files stay the same across commits).
# Found anew at every build by a script that rewrites the header only when the commit changes;
# only core/version_info.cpp includes it, compiled on its own (outside the unity batches), so a
# new commit recompiles that one file and relinks the tools.
set(GS_COMMIT_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/core/git_commit.h)
add_custom_target(gs_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${GS_COMMIT_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${GS_COMMIT_HEADER}
  VERBATIM)
add_dependencies(gs_core gs_git_commit)
set_source_files_properties(core/version_info.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
gs_add_module(visibility DEPS gs_core)
gs_add_module(polygonize DEPS gs_core)
gs_add_module(simplify DEPS gs_core)
gs_add_module(sweep DEPS gs_core)
gs_add_module(certify DEPS gs_core gs_visibility)
gs_add_module(cover DEPS gs_core gs_visibility gs_certify)
gs_add_module(assign DEPS gs_core gs_certify)
gs_add_module(fly DEPS gs_core)
gs_add_module(verify DEPS gs_core gs_visibility)
gs_add_module(render DEPS gs_core gs_visibility)
# report.html's template, style and script (lib/render/report/) compiled into gs_render, so the
# tool writes the page without reading files at run time.
foreach(asset report.html report.css report.js)
  string(REPLACE "." "_" symbol ${asset})
  set(source ${CMAKE_CURRENT_SOURCE_DIR}/render/report/${asset})
  set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated/render/${symbol}.cpp)
  add_custom_command(OUTPUT ${generated}
                     COMMAND ${CMAKE_COMMAND} -DINPUT=${source} -DOUTPUT=${generated} -DSYMBOL=${symbol}
                             -P ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
                     DEPENDS ${source} ${PROJECT_SOURCE_DIR}/cmake/embed.cmake
                     COMMENT "Embedding render/report/${asset}" VERBATIM)
  target_sources(gs_render PRIVATE ${generated})
  # A byte array, nothing to share with a unity batch: compiled on its own, so editing the script
  # recompiles only its array.
  set_source_files_properties(${generated} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endforeach()
gs_add_module(export DEPS gs_core gs_visibility)
set(GS_ALL_MODULES gs_visibility gs_certify gs_polygonize gs_simplify gs_sweep gs_cover gs_assign gs_fly gs_verify gs_render gs_export
    PARENT_SCOPE)
