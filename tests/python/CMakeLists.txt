# The Python package, through pytest, on the module in build/python.
if(TARGET powercrust_python)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE no_pytest
                  OUTPUT_QUIET ERROR_QUIET)
  if(no_pytest EQUAL 0)
    add_test(NAME python.pytest
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR})
    set(environment "PYTHONPATH=${CMAKE_BINARY_DIR}/python")
    if(TARGET powercrust)  # test_app_identity.py compares with the app
      list(APPEND environment "POWERCRUST_APP=$<TARGET_FILE:powercrust>")
    endif()
    set_tests_properties(python.pytest PROPERTIES TIMEOUT 900 ENVIRONMENT "${environment}")
  else()
    message(STATUS "python.pytest: skipped (${Python3_EXECUTABLE} has no pytest: python3-pytest)")
  endif()
endif()
