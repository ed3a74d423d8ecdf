cmake_minimum_required(VERSION 3.20)
project(bfree VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(BFREE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BFREE_BUILD_BENCH "Build the Google Benchmark binary" ON)

# Every dependency is a Debian 12 package (see ../shared/DESIGN.md); nothing is downloaded.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)

add_compile_options(-Wall -Wextra)
# GCC 12 warns falsely inside OpenMesh and Eigen headers.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-maybe-uninitialized)
endif()

add_subdirectory(core)
add_subdirectory(app)

if(BFREE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BFREE_BUILD_BENCH)
  add_subdirectory(tests/bench)
endif()
