# The `starling` Python package (docs/PYTHON.md): the pybind11 extension
# starling._starling and the pure-Python modules beside it, assembled in
# build/python/starling/ so that PYTHONPATH=build/python finds it.
# An instrumented core cannot be loaded by the system's (uninstrumented) interpreter.
if(STARLING_SANITIZE OR STARLING_TSAN OR STARLING_FUZZ)
  message(STATUS "Python package: off in sanitizer and fuzzing builds")
  return()
endif()
# The Debian packages (numpy, pandas) belong to the system's python3; another
# python3 first on PATH (pyenv, conda) may lack them, so the first python3 on
# PATH that imports numpy is taken, unless -DPython3_EXECUTABLE names one.
function(starling_python_has_numpy result candidate)
  execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    set(${result} FALSE PARENT_SCOPE)
  endif()
endfunction()
if(NOT Python3_EXECUTABLE)
  find_program(STARLING_PYTHON3 NAMES python3 VALIDATOR starling_python_has_numpy)
  if(STARLING_PYTHON3)
    set(Python3_EXECUTABLE ${STARLING_PYTHON3} CACHE FILEPATH "The python3 the package is built for")
  endif()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "Python package: off (needs python3-dev and python3-pybind11; scripts/setup installs them)")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE numpy_missing OUTPUT_QUIET ERROR_QUIET)
if(numpy_missing)
  message(WARNING "Python package: off, ${Python3_EXECUTABLE} cannot import numpy; "
                  "pass -DPython3_EXECUTABLE=<the python3 that has python3-numpy>")
  return()
endif()
message(STATUS "Python package: build/python/starling for ${Python3_EXECUTABLE} (pybind11 ${pybind11_VERSION})")

# The extension links the static core into a shared object.
get_property(starling_layer_targets GLOBAL PROPERTY STARLING_LAYER_TARGETS)
set_property(TARGET ${starling_layer_targets} starling_mpi_driver PROPERTY POSITION_INDEPENDENT_CODE ON)

set(STARLING_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
file(GLOB STARLING_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO (its link-time warnings from libstdc++; and the core is not built with it), no strip.
pybind11_add_module(_starling MODULE NO_EXTRAS ${STARLING_BINDING_SOURCES})
target_link_libraries(_starling PRIVATE starling_core)
target_include_directories(_starling PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(_starling PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${STARLING_PYTHON_DIR}/starling)

# The pure-Python modules, copied at build time so an edit is picked up by the next build.
file(GLOB STARLING_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/starling/*.py)
set(copied)
foreach(src ${STARLING_PY_SOURCES})
  get_filename_component(name ${src} NAME)
  set(dst ${STARLING_PYTHON_DIR}/starling/${name})
  add_custom_command(OUTPUT ${dst} COMMAND ${CMAKE_COMMAND} -E copy ${src} ${dst} DEPENDS ${src}
                     COMMENT "Python package: ${name}")
  list(APPEND copied ${dst})
endforeach()
add_custom_target(starling_python ALL DEPENDS ${copied} _starling)

# The pytest suite (label python): the package against the CLI, see python/tests/.
if(STARLING_BUILD_TESTS)
  add_test(NAME python_package
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
            --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest)
  set_tests_properties(python_package PROPERTIES LABELS python TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${STARLING_PYTHON_DIR};STARLING_EXE=$<TARGET_FILE:starling>;STARLING_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
endif()
