# SPAPLAN_PYTHON: the Python module (python/, docs/api.md, "Python"). Read by the
# root CMakeLists before any library is added, because the static libraries
# linked into the module (a shared object) must then be compiled with -fPIC.
# It sets SPAPLAN_PYTHON_MODULE (ON: the module is built).
#
# AUTO (default): on when pybind11 (pybind11-dev) and Python's headers
# (python3-dev) are found, decided again at every configure; ON: they must
# be found; OFF: no module. Always off in the sanitizer and fuzz builds
# (SPAPLAN_SANITIZE, SPAPLAN_FUZZ: both instrument the libraries with ASan):
# an ASan module cannot be loaded into an uninstrumented python without
# LD_PRELOAD of the ASan runtime, so the Python tests could not run there.
#
# Which python: the one given by -DPython3_EXECUTABLE=..., else Debian's
# /usr/bin/python3 when it exists and no virtualenv is active (the one
# scripts/bootstrap installs python3-pytest for: a pyenv or conda python
# earlier in PATH would build a module that Debian's pytest cannot test),
# else CMake's search.
set(SPAPLAN_PYTHON AUTO CACHE STRING "Build the Python module: AUTO (when pybind11 and python3-dev are found), ON or OFF")
set_property(CACHE SPAPLAN_PYTHON PROPERTY STRINGS AUTO ON OFF)
set(SPAPLAN_PYTHON_MODULE OFF)
if(SPAPLAN_SANITIZE OR SPAPLAN_FUZZ)
  if(NOT SPAPLAN_PYTHON STREQUAL "AUTO" AND SPAPLAN_PYTHON)
    message(WARNING "SPAPLAN_PYTHON: no module in this build: an ASan module cannot be loaded into an "
                    "uninstrumented python (SPAPLAN_SANITIZE / SPAPLAN_FUZZ)")
  endif()
elseif(SPAPLAN_PYTHON STREQUAL "AUTO" OR SPAPLAN_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND NOT DEFINED ENV{VIRTUAL_ENV} AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The python the module is built for")
  endif()
  find_package(Python3 3.8 COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    # After Python3: pybind11 then uses it (its FindPython mode).
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(SPAPLAN_PYTHON_MODULE ON)
  elseif(NOT SPAPLAN_PYTHON STREQUAL "AUTO")
    message(FATAL_ERROR "SPAPLAN_PYTHON: pybind11 or Python's headers not found (scripts/bootstrap installs "
                        "pybind11-dev and python3-dev)")
  endif()
endif()
if(SPAPLAN_PYTHON_MODULE)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  message(STATUS "spaplan: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")
else()
  message(STATUS "spaplan: no Python module (SPAPLAN_PYTHON=${SPAPLAN_PYTHON})")
endif()
