# dustflow-plot: registers the Python tests of tests/plot/ with CTest (label "plot").
# They run Debian's /usr/bin/python3 (python3-numpy, -matplotlib, -xarray, -netcdf4; ffmpeg for the
# animation test), headless (Agg), on a small real run made with the dustflow binary.
#   ctest -L plot --output-on-failure
set(DUSTFLOW_PLOT_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter for dustflow-plot")
set(_plot_tests_dir ${CMAKE_CURRENT_SOURCE_DIR}/../tests/plot)

execute_process(
  COMMAND ${DUSTFLOW_PLOT_PYTHON} -c "import numpy, matplotlib, xarray, netCDF4"
  RESULT_VARIABLE _plot_py_ok OUTPUT_QUIET ERROR_QUIET)
if(NOT _plot_py_ok EQUAL 0)
  message(WARNING "dustflow-plot tests disabled: ${DUSTFLOW_PLOT_PYTHON} lacks numpy, matplotlib, "
                  "xarray or netCDF4 (run scripts/setup.sh)")
  return()
endif()

foreach(_module reader views animate cli fates)
  add_test(NAME plot_${_module}
           COMMAND ${DUSTFLOW_PLOT_PYTHON} -m unittest -v test_${_module}
           WORKING_DIRECTORY ${_plot_tests_dir})
  set_tests_properties(plot_${_module} PROPERTIES
    LABELS plot
    TIMEOUT 180
    ENVIRONMENT "DUSTFLOW_BINARY=$<TARGET_FILE:dustflow>;MPLBACKEND=Agg")
endforeach()

# The Python package dustflow (python/dustflow_module.cmake): pytest tests of tests/python/
# (Debian python3-pytest, python3-pandas), label "python", on the build tree's copy.
if(TARGET dustflow_python)
  execute_process(COMMAND ${DUSTFLOW_PLOT_PYTHON} -c "import pytest, pandas"
    RESULT_VARIABLE _pytest_ok OUTPUT_QUIET ERROR_QUIET)
  if(NOT _pytest_ok EQUAL 0)
    message(WARNING "dustflow Python package tests disabled: ${DUSTFLOW_PLOT_PYTHON} lacks pytest "
                    "or pandas (run scripts/setup.sh)")
    return()
  endif()
  add_test(NAME python_dustflow
           COMMAND ${DUSTFLOW_PLOT_PYTHON} -m pytest -q -rs -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/../tests/python)
  set_tests_properties(python_dustflow PROPERTIES
    LABELS python
    TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;DUSTFLOW_BINARY=$<TARGET_FILE:dustflow>")
endif()
