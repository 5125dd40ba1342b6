# GoogleTest suites, one folder per module; run with ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

# A test executable linked with GoogleTest's main, registered with ctest.
function(powercrust_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()

add_subdirectory(support)
add_subdirectory(core)
foreach(area mesh pcl scan2solid apps report python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
