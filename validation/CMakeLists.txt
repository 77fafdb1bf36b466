# The validation suite (docs/validation.md): one CTest test per case folder, label
# "validation", each running the case's analysis.py, which runs dustflow on the case's TOML,
# compares with the analytic expectation and writes outputs/validation/<case>.json and .png.
# The last test assembles outputs/validation/REPORT.md.
set(DUSTFLOW_VALIDATION_PYTHON "/usr/bin/python3" CACHE FILEPATH
    "Python 3.11+ with numpy, xarray, netCDF4 and matplotlib, for the validation suite")
set(DUSTFLOW_VALIDATION_OUT "${CMAKE_SOURCE_DIR}/outputs/validation")

set(DUSTFLOW_VALIDATION_CASES
  01_stopping
  02_damped_oscillator
  03_stratified_settling
  04_radial_drift
  05_radiation_orbit
  06_orbital_periods
  07_event_timing
  08_method_switching
  09_convergence)

set(_validation_tests "")
foreach(case IN LISTS DUSTFLOW_VALIDATION_CASES)
  add_test(NAME validation.${case}
    COMMAND ${DUSTFLOW_VALIDATION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/${case}/analysis.py
            --dustflow $<TARGET_FILE:dustflow>
            --case-dir ${CMAKE_CURRENT_SOURCE_DIR}/${case}
            --out-dir ${DUSTFLOW_VALIDATION_OUT})
  set_tests_properties(validation.${case} PROPERTIES
    LABELS validation
    TIMEOUT 300
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
  list(APPEND _validation_tests validation.${case})
endforeach()

add_test(NAME validation.report
  COMMAND ${DUSTFLOW_VALIDATION_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/common/report.py
          --out-dir ${DUSTFLOW_VALIDATION_OUT} ${DUSTFLOW_VALIDATION_CASES})
set_tests_properties(validation.report PROPERTIES
  LABELS validation
  DEPENDS "${_validation_tests}"
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
