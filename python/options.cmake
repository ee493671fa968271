# SPAPLAN_PYTHON: the Python module (python/, docs/python.md). Read by the
# root CMakeLists before any library is added, because the static libraries
# linked into the module (a shared object) must then be compiled with -fPIC.
#
# Default: on when pybind11 (pybind11-dev) and Python's headers (python3-dev)
# are found; off in the sanitizer and fuzz builds (SPAPLAN_SANITIZE,
# SPAPLAN_FUZZ, both instrument the libraries with ASan): an ASan module
# cannot be loaded into an uninstrumented python without LD_PRELOAD of the
# ASan runtime, so the Python tests could not run there.
#
# Which python: the one given by -DPython3_EXECUTABLE=..., else Debian's
# /usr/bin/python3 when it exists (the one scripts/bootstrap installs
# python3-pytest for; a pyenv or conda python earlier in PATH would build a
# module whose tests that pytest cannot import), else the first in PATH.
set(spaplan_python_default OFF)
if(NOT SPAPLAN_SANITIZE AND NOT SPAPLAN_FUZZ AND NOT (DEFINED SPAPLAN_PYTHON AND NOT SPAPLAN_PYTHON))
  if(NOT DEFINED Python3_EXECUTABLE AND NOT DEFINED ENV{VIRTUAL_ENV} AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The python the module is built for")
  endif()
  find_package(Python3 3.8 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    # After Python3: pybind11 then uses it (its FindPython mode).
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(spaplan_python_default ON)
  endif()
endif()
option(SPAPLAN_PYTHON "Build the Python module (needs pybind11-dev and python3-dev)" ${spaplan_python_default})
if(SPAPLAN_PYTHON)
  if(SPAPLAN_SANITIZE OR SPAPLAN_FUZZ)
    message(FATAL_ERROR "SPAPLAN_PYTHON: not with SPAPLAN_SANITIZE or SPAPLAN_FUZZ (an ASan module cannot be loaded into an "
                        "uninstrumented python); configure with -DSPAPLAN_PYTHON=OFF")
  endif()
  if(NOT Python3_FOUND OR NOT pybind11_FOUND)
    message(FATAL_ERROR "SPAPLAN_PYTHON: pybind11 or Python's headers not found (scripts/bootstrap installs "
                        "pybind11-dev and python3-dev)")
  endif()
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  message(STATUS "spaplan: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")
else()
  message(STATUS "spaplan: no Python module (SPAPLAN_PYTHON is OFF)")
endif()
