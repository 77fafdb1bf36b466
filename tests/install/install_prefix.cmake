cmake_minimum_required(VERSION 3.16)
# `cmake --install` into a temporary prefix, then the installed programs (CTest install_prefix,
# label "unit"): P/bin/dustflow --version, the bash completion, the data folder it finds, P/bin/dustflow plot --help (which must list the
# views), P/bin/dustflow-plot --help, and the Python packages and docs in their places.
#   cmake -DBUILD_DIR=build -DPREFIX=/tmp/p -P tests/install/install_prefix.cmake
file(REMOVE_RECURSE ${PREFIX})
set(_components cli plot doc data)
if(EXISTS ${BUILD_DIR}/python/dustflow/.sources_copied)
  file(GLOB _native ${BUILD_DIR}/python/dustflow/_native*.so)
  if(_native)
    list(APPEND _components python)   # the pybind11 module is built: install it too
  endif()
endif()
foreach(_c ${_components})
  execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX} --component ${_c}
    RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_VARIABLE _err)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "cmake --install --component ${_c} failed: ${_err}")
  endif()
endforeach()

function(expect_run what expect_regex)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err
    WORKING_DIRECTORY ${PREFIX})
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "${what}: exit ${_rc}: ${_err}")
  endif()
  if(NOT _out MATCHES "${expect_regex}")
    message(FATAL_ERROR "${what}: output does not match '${expect_regex}':\n${_out}")
  endif()
endfunction()

# Run from the prefix with the source and build trees out of reach of the environment.
unset(ENV{DUSTFLOW_PLOT})
unset(ENV{DUSTFLOW_BINARY})
unset(ENV{PYTHONPATH})
expect_run("dustflow --version" "dustflow [0-9]+\\.[0-9]+" ${PREFIX}/bin/dustflow --version)
set(_views "paths.*paths3d.*timeline.*cells.*snapshots.*animate.*fates.*info")
expect_run("dustflow plot --help" "${_views}" ${PREFIX}/bin/dustflow plot --help)
expect_run("dustflow-plot --help" "${_views}" ${PREFIX}/bin/dustflow-plot --help)
# the installed dustflow-plot uses the installed package, not the source tree's
set(_probe "import runpy, sys
sys.argv = ['dustflow-plot', 'info', '${PREFIX}/none.nc']
try:
    runpy.run_path('${PREFIX}/bin/dustflow-plot', run_name='__main__')
except SystemExit:
    pass
print(sys.modules['dustflow_plot'].__file__)")
expect_run("dustflow_plot location" "^${PREFIX}/lib/dustflow/python/dustflow_plot/__init__.py"
  /usr/bin/python3 -c "${_probe}")
foreach(_f bin/dustflow bin/dustflow-plot lib/dustflow/python/dustflow_plot/views/paths.py
           share/bash-completion/completions/dustflow
           share/doc/dustflow/README.md share/doc/dustflow/docs/plotting.md
           share/dustflow/data/optical/README.md
           share/dustflow/data/optical/ol-mg50-Dorschner1995.lnk)
  if(NOT EXISTS ${PREFIX}/${_f})
    message(FATAL_ERROR "not installed: ${PREFIX}/${_f}")
  endif()
endforeach()
if(python IN_LIST _components AND NOT EXISTS ${PREFIX}/lib/dustflow/python/dustflow/__init__.py)
  message(FATAL_ERROR "not installed: the Python package dustflow in ${PREFIX}/lib/dustflow/python")
endif()
# the installed binary reads the installed data folder (P/share/dustflow/data): the built-in
# radfield.optical_constants of the effective configuration points there
file(WRITE ${PREFIX}/data_probe.toml
  "[radfield]\nspectral = \"bands\"\n[[grains]]\nrho_rstar = 46\ntau = 0.1\n")
expect_run("installed data folder"
  "optical_constants = \"${PREFIX}/share/dustflow/data/optical/ol-mg50-Dorschner1995.lnk\""
  ${PREFIX}/bin/dustflow check ${PREFIX}/data_probe.toml)
# the installed completion offers the subcommands
file(WRITE ${PREFIX}/completion_probe.sh
  "source ${PREFIX}/share/bash-completion/completions/dustflow\n"
  "COMP_WORDS=(dustflow '')\nCOMP_CWORD=1\n_dustflow\necho \"\${COMPREPLY[*]}\"\n")
expect_run("bash completion" "^run check fields" bash ${PREFIX}/completion_probe.sh)
message(STATUS "installed into ${PREFIX}: ${_components}")
