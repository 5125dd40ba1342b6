# Power Crust toolkit (Amenta, Choi, Kolluri 2001).
# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.16)
# C is declared because PCL's config loads VTK, whose config needs MPI's C target.
project(PowerCrust VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(POWERCRUST_BUILD_TESTS "Build the GoogleTest suite" ON)
option(POWERCRUST_BUILD_BENCH "Build the benchmarks" ON)
option(POWERCRUST_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(POWERCRUST_FUZZ "Build only the libFuzzer harnesses of tests/fuzz (clang++)" OFF)
option(POWERCRUST_PYTHON "Build the Python module (when pybind11 and the Python headers are found)" ON)

add_compile_options(-Wall -Wextra)
if(POWERCRUST_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(POWERCRUST_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)  # the readers alone: no CGAL, OpenMesh or PCL
  return()
endif()

include(GNUInstallDirs)
include(cmake/module_library.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
# oneTBB runs CGAL's point-set processing (the noise handling) on all cores;
# without it that runs on one.
find_package(TBB QUIET CONFIG)
include(CGAL_TBB_support)
# Every target that includes a CGAL header links powercrust_cgal, never
# CGAL::CGAL alone: CGAL_LINKED_WITH_TBB changes the layout of CGAL's classes
# (Kd_tree gains TBB members), so translation units built with and without it
# that instantiate the same template break the one-definition rule (ASan saw
# an AABB tree's kd-tree built with one layout and deleted with the other).
add_library(powercrust_cgal INTERFACE)
target_link_libraries(powercrust_cgal INTERFACE CGAL::CGAL)
if(TARGET CGAL::TBB_support)
  set(POWERCRUST_WITH_TBB ON)
  target_link_libraries(powercrust_cgal INTERFACE CGAL::TBB_support)
else()
  set(POWERCRUST_WITH_TBB OFF)
endif()
# The libraries are static: their private link to it is exported as well.
set_target_properties(powercrust_cgal PROPERTIES EXPORT_NAME cgal)
install(TARGETS powercrust_cgal EXPORT PowerCrustTargets)
find_package(OpenMesh REQUIRED CONFIG)
find_package(PCL 1.10 REQUIRED COMPONENTS common io search kdtree features filters registration surface)
find_package(CLI11 QUIET CONFIG)

add_subdirectory(modules/core)
add_subdirectory(modules/scan)  # PCL and core only
add_subdirectory(modules/mesh)
add_subdirectory(modules/report)
add_subdirectory(modules/pcl)
if(POWERCRUST_PYTHON)
  add_subdirectory(modules/python)  # modules/core and modules/mesh only, never PCL
endif()
add_subdirectory(apps)
add_subdirectory(examples)

if(POWERCRUST_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(POWERCRUST_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(cmake/install.cmake)
