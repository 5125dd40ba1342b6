# SPDX-License-Identifier: GPL-3.0-or-later
# The HTML report: its C++ parts (GoogleTest), then the page in a real
# browser (headless Chromium from file://, tests/report/browser_test.sh).
if(NOT TARGET powercrust_report)
  return()
endif()
# Not powercrust_add_test: the prefix lets `ctest -R report` pick these too.
add_executable(report_tests report_test.cpp)
target_include_directories(report_tests PRIVATE ${PROJECT_SOURCE_DIR}/modules/report/src)
target_link_libraries(report_tests PRIVATE PowerCrust::report powercrust_test_support GTest::gtest
                      GTest::gtest_main)
gtest_discover_tests(report_tests TEST_PREFIX "report." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)

add_executable(report_fixture report_fixture.cpp)
target_link_libraries(report_fixture PRIVATE PowerCrust::report powercrust_test_support)

# Chromium comes from scripts/install-deps.sh; without it the browser test
# reports itself skipped (exit 77) rather than passing.
if(TARGET powercrust)
  add_test(NAME report_browser
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.sh $<TARGET_FILE:report_fixture>
                   $<TARGET_FILE:powercrust> ${CMAKE_CURRENT_BINARY_DIR}/browser)
  set_tests_properties(report_browser PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
endif()
