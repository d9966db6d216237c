cmake_minimum_required(VERSION 3.20)
project(gsearch VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GS_FUZZ "Build libFuzzer harnesses (needs clang)" OFF)
option(GS_BENCH "Build the benchmarks (tests/bench; not run by ctest)" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wno-unused-parameter)
if(GS_SANITIZE OR GS_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(GS_SANITIZE)
  # The sanitizer build runs in CI beside the plain one: -O1 (what the sanitizers are tuned for)
  # and line tables only (enough for file:line in reports) build it much faster than -O2 -g.
  add_compile_options(-O1 -g1)
endif()
if(GS_FUZZ)
  # Coverage feedback for libFuzzer in all our code; only the harnesses link libFuzzer's main
  # (tests/fuzz/). scripts/fuzz configures this build in build-fuzz/.
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GS_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# CGAL's configuration would otherwise force its own build type warnings and flags.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
# Debian splits OpenCV; its CMake package config comes only with the full libopencv-dev, so the
# three modules we use are found directly.
find_path(OpenCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(module core imgproc imgcodecs)
  find_library(OpenCV_${module}_LIBRARY opencv_${module} REQUIRED)
  add_library(opencv_${module} UNKNOWN IMPORTED)
  set_target_properties(opencv_${module} PROPERTIES IMPORTED_LOCATION ${OpenCV_${module}_LIBRARY}
                        INTERFACE_INCLUDE_DIRECTORIES ${OpenCV_INCLUDE_DIR})
endforeach()
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GDAL REQUIRED)
find_package(Threads REQUIRED)

set(GS_VERSION ${PROJECT_VERSION})
enable_testing()

add_subdirectory(lib)
add_subdirectory(tools)
add_subdirectory(tests)
if(GS_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
