# libFuzzer harnesses for the readers. Configured on their own (clang only):
#   CXX=clang++ cmake -S . -B build-fuzz -DPOWERCRUST_FUZZ=ON
# The top-level CMakeLists then builds nothing else, and these targets compile
# only the reader sources (plain C++ and Eigen headers; no CGAL, OpenMesh
# or PCL). scripts/fuzz.sh [SECONDS] builds and runs them.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "POWERCRUST_FUZZ needs clang++ (libFuzzer): configure with CXX=clang++")
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
set(mesh_src ${PROJECT_SOURCE_DIR}/modules/mesh/src)

# The point readers of modules/mesh, instrumented for coverage.
add_library(fuzz_point_readers STATIC
  ${mesh_src}/read_error.cpp
  ${mesh_src}/number_parse.cpp
  ${mesh_src}/point_collector.cpp
  ${mesh_src}/xyz_reader.cpp
  ${mesh_src}/ply_header.cpp
  ${mesh_src}/ply_values.cpp
  ${mesh_src}/ply_reader.cpp
)
# scan2solid's .conf parser and the pose it builds.
add_library(fuzz_conf_parser STATIC
  ${PROJECT_SOURCE_DIR}/modules/scan/src/conf_file.cpp
  ${PROJECT_SOURCE_DIR}/modules/scan/src/scan_pose.cpp
)
foreach(lib fuzz_point_readers fuzz_conf_parser)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${sanitizers})
  target_include_directories(${lib} PUBLIC ${mesh_src} ${PROJECT_SOURCE_DIR}/modules/mesh/include
                                           ${PROJECT_SOURCE_DIR}/modules/core/include)
  target_link_libraries(${lib} PUBLIC Eigen3::Eigen)
endforeach()
target_include_directories(fuzz_conf_parser PUBLIC ${PROJECT_SOURCE_DIR}/modules/scan/include)

set(FUZZ_SECONDS 20 CACHE STRING "Seconds per harness for the ctest fuzz runs")
foreach(reader xyz ply conf)
  set(harness fuzz_${reader})
  add_executable(${harness} fuzz_${reader}.cpp)
  target_compile_options(${harness} PRIVATE -fsanitize=fuzzer ${sanitizers})
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer ${sanitizers})
  target_link_libraries(${harness} PRIVATE
                        $<IF:$<STREQUAL:${reader},conf>,fuzz_conf_parser,fuzz_point_readers>)
  # Every seed once (fast), then a short run from the seeds; new inputs go
  # to the build tree, never into the checked-in corpus.
  add_test(NAME ${harness}_seeds
           COMMAND ${harness} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${reader})
  add_test(NAME ${harness}_run
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:${harness}>
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${reader} ${CMAKE_BINARY_DIR}/fuzz-out/${reader}
                   ${FUZZ_SECONDS})
  set_tests_properties(${harness}_run PROPERTIES TIMEOUT 7200)
endforeach()
