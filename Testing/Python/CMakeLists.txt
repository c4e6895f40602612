# Scripted module tests (pytest, Debian's python3-pytest) of the tumorvis Python module, run
# with the interpreter the module was built for and PYTHONPATH=<build>/python. A setup test
# generates the sample study and three cohort patients once (kept in the build tree).
set(tv_python_env ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
  TUMORVIS_CLI=$<TARGET_FILE:tumorvis> TUMORVIS_TEST_DATA=${CMAKE_CURRENT_BINARY_DIR}/data
  TUMORVIS_CH2_PATH=${TUMORVIS_CH2_PATH})
add_test(NAME Python_test_data_is_generated
  COMMAND ${tv_python_env} ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/generate_test_data.py)
set_tests_properties(Python_test_data_is_generated PROPERTIES FIXTURES_SETUP tv_python_data TIMEOUT 600)
foreach(module study comparison rendering cohort)
  add_test(NAME Python_${module}_module_test
    COMMAND ${tv_python_env} ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/test_${module}.py)
  set_tests_properties(Python_${module}_module_test PROPERTIES FIXTURES_REQUIRED tv_python_data TIMEOUT 600)
endforeach()
