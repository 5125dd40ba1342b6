# modules/python: the Python package `powercrust` (pybind11), depending on
# modules/core and modules/mesh only. Built into build/python/powercrust/
# (so PYTHONPATH=build/python imports it) and installed into the
# interpreter's dist-/site-packages under the install prefix.

# The interpreter: one given with -DPython3_EXECUTABLE, else the first of
# `python3` on PATH and Debian's /usr/bin/python3 that has numpy (a pyenv or
# venv python3 first on PATH may lack it; scripts/install-deps.sh installs
# it for Debian's).
if(NOT Python3_EXECUTABLE)
  find_program(POWERCRUST_PATH_PYTHON3 python3)
  foreach(candidate ${POWERCRUST_PATH_PYTHON3} /usr/bin/python3)
    if(EXISTS ${candidate})
      execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE no_numpy
                      OUTPUT_QUIET ERROR_QUIET)
      if(no_numpy EQUAL 0)
        set(Python3_EXECUTABLE ${candidate} CACHE FILEPATH "Python for the powercrust module")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "powercrust Python module: skipped (needs pybind11-dev and python3-dev)")
  return()
endif()
message(STATUS "powercrust Python module: for ${Python3_EXECUTABLE} (${Python3_VERSION})")

set(POWERCRUST_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/powercrust)
# No link-time optimisation (pybind11's default when this is undefined):
# the bindings are thin, and its link ran serially with a warning in every
# build ("lto-wrapper: using serial compilation of 5 LTRANS jobs").
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(powercrust_python MODULE
  src/module.cpp
  src/options_binding.cpp
  src/points_input.cpp
  src/progress_bridge.cpp
  src/result_object.cpp
  src/result_stats.cpp
  src/result_binding.cpp
)
target_link_libraries(powercrust_python PRIVATE PowerCrust::core PowerCrust::mesh)
target_compile_definitions(powercrust_python PRIVATE POWERCRUST_VERSION="${PROJECT_VERSION}")
set_target_properties(powercrust_python PROPERTIES OUTPUT_NAME _powercrust
                      LIBRARY_OUTPUT_DIRECTORY ${POWERCRUST_PYTHON_DIR})

# The pure-Python part next to the extension; configure_file re-copies on
# change.
set(POWERCRUST_PYTHON_FILES __init__.py _converters.py)
foreach(file ${POWERCRUST_PYTHON_FILES})
  configure_file(powercrust/${file} ${POWERCRUST_PYTHON_DIR}/${file} COPYONLY)
endforeach()

# <prefix>/lib/pythonX.Y/dist-packages on Debian (on the default sys.path
# for /usr/local), site-packages elsewhere.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
    "import sys; v = 'python%d.%d' % sys.version_info[:2]; d = 'dist-packages' if any(p.endswith('dist-packages') for p in sys.path) else 'site-packages'; print('lib/' + v + '/' + d)"
  OUTPUT_VARIABLE default_python_dir OUTPUT_STRIP_TRAILING_WHITESPACE)
set(POWERCRUST_PYTHON_INSTALL_DIR ${default_python_dir} CACHE STRING
    "Where `cmake --install` puts the powercrust package, relative to the prefix")
install(TARGETS powercrust_python LIBRARY DESTINATION ${POWERCRUST_PYTHON_INSTALL_DIR}/powercrust)
foreach(file ${POWERCRUST_PYTHON_FILES})
  install(FILES powercrust/${file} DESTINATION ${POWERCRUST_PYTHON_INSTALL_DIR}/powercrust)
endforeach()
