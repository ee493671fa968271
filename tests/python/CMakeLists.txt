# The Python module's tests (pytest, tests/python/test_spaplan.py), one ctest
# test. Not registered when the module is not built (python/options.cmake:
# SPAPLAN_PYTHON OFF, no pybind11, the sanitizer and fuzz builds); skipped
# when the module's python has no pytest.
if(NOT SPAPLAN_PYTHON_MODULE)
  message(STATUS "tests/python: not registered (no Python module in this build: SPAPLAN_PYTHON, docs/api.md, section Python)")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE spaplan_no_pytest OUTPUT_QUIET ERROR_QUIET)
if(spaplan_no_pytest)
  add_test(NAME python.pytest COMMAND ${Python3_EXECUTABLE} -c
           "print('skipped: pytest is not installed for ${Python3_EXECUTABLE} (scripts/bootstrap installs python3-pytest)'); raise SystemExit(77)")
else()
  # -p no:cacheprovider and no bytecode: nothing written into the source tree.
  add_test(NAME python.pytest COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
endif()
set_tests_properties(python.pytest PROPERTIES SKIP_RETURN_CODE 77
  ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:spaplan_python>;PYTHONDONTWRITEBYTECODE=1;SPAPLAN_SOURCE_DIR=${PROJECT_SOURCE_DIR};SPAPLAN_EXE=$<TARGET_FILE:spaplan>")
