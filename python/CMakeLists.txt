# The Python module simauv (pybind11), built into ${CMAKE_BINARY_DIR}/python/simauv so that
# `PYTHONPATH=build/python python3 -c "import simauv"` works from the build tree.
# Debian's python3 (the one python3-dev, python3-numpy and pybind11-dev are for), not a
# pyenv or virtualenv python first on PATH; -DPython3_EXECUTABLE=... overrides.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
set(PYTHON_EXECUTABLE ${Python3_EXECUTABLE})  # pybind11's own search
find_package(Python3 COMPONENTS Interpreter Development QUIET)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "simauv Python module: off (needs python3-dev and pybind11-dev; scripts/setup.sh installs them)")
  return()
endif()
message(STATUS "simauv Python module: on (Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION})")
pybind11_add_module(simauv_python simauv_module.cc)
set_target_properties(simauv_python PROPERTIES OUTPUT_NAME _simauv
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/simauv)
target_link_libraries(simauv_python PRIVATE simauv_identify simauv_endurance simauv_optimize simauv_missions simauv_core)
target_compile_definitions(simauv_python PRIVATE SIMAUV_SOURCE_DATA_DIR="${SIMAUV_DATA_DIR}")
# The pure-Python part beside the extension.
configure_file(simauv/__init__.py ${CMAKE_BINARY_DIR}/python/simauv/__init__.py COPYONLY)
if(SIMAUV_TESTS)
  add_test(NAME python.Tests COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.Tests PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SIMAUV_SOURCE_DIR=${PROJECT_SOURCE_DIR}" TIMEOUT 600)
endif()
