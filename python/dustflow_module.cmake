# The Python package `dustflow` (python/dustflow/): the pybind11 module dustflow._native
# (Debian pybind11-dev, python3-pybind11) linked with dustflow_lib, for Debian's /usr/bin/python3.
# The build tree holds an importable copy in build/python (with dustflow_plot, which it uses):
#   PYTHONPATH=build/python /usr/bin/python3 -c "import dustflow"
# and `cmake --install build --component python` installs both packages into
# DUSTFLOW_PYTHON_SITE (default: PREFIX/lib/dustflow/python; the user site-packages with
# -DDUSTFLOW_PYTHON_SITE=$(/usr/bin/python3 -m site --user-site)).
option(DUSTFLOW_PYTHON "Build the Python package dustflow (pybind11)" ON)
if(NOT DUSTFLOW_PYTHON)
  return()
endif()
set(DUSTFLOW_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python of the dustflow package")
set(Python_EXECUTABLE ${DUSTFLOW_PYTHON_EXECUTABLE})
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG)
if(NOT pybind11_FOUND)
  message(WARNING "Python package dustflow not built: pybind11 not found (Debian pybind11-dev "
                  "python3-pybind11; run scripts/setup.sh)")
  return()
endif()
# DUSTFLOW_PYTHON_SITE (CMakeLists.txt): default lib/dustflow/python under the install prefix.

# The library once more, position-independent for the shared module (the CLI's dustflow_lib
# stays as it is, so its measured performance does not change).
add_library(dustflow_lib_pic STATIC EXCLUDE_FROM_ALL ${DUSTFLOW_LIB_SOURCES})
set_target_properties(dustflow_lib_pic PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(dustflow_lib_pic PUBLIC ${CMAKE_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(dustflow_lib_pic PUBLIC $<TARGET_PROPERTY:dustflow_lib,INTERFACE_LINK_LIBRARIES>)
set(_py_build ${CMAKE_BINARY_DIR}/python)
pybind11_add_module(dustflow_python MODULE ${CMAKE_SOURCE_DIR}/python/dustflow/_native.cpp)
set_target_properties(dustflow_python PROPERTIES OUTPUT_NAME _native
  LIBRARY_OUTPUT_DIRECTORY ${_py_build}/dustflow)
target_link_libraries(dustflow_python PRIVATE dustflow_lib_pic)
# The HDF5 under netCDF (Debian's serial libhdf5): the module turns off its error printing.
find_path(DUSTFLOW_HDF5_INCLUDE_DIR hdf5.h PATH_SUFFIXES hdf5/serial)
find_library(DUSTFLOW_HDF5_LIBRARY NAMES hdf5_serial hdf5)
target_include_directories(dustflow_python PRIVATE ${DUSTFLOW_HDF5_INCLUDE_DIR})
target_link_libraries(dustflow_python PRIVATE ${DUSTFLOW_HDF5_LIBRARY})
file(GLOB _dustflow_py CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/dustflow/*.py)
file(GLOB _dustflow_files_py CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/dustflow/files/*.py)
file(GLOB _dustflow_plot_py CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/dustflow_plot/*.py)
file(GLOB _dustflow_plot_views_py CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/python/dustflow_plot/views/*.py)
# The .py files are copied whenever one of them changes, also without relinking the module.
set(_py_stamp ${_py_build}/dustflow/.sources_copied)
add_custom_command(OUTPUT ${_py_stamp}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${_py_build}/dustflow ${_py_build}/dustflow/files
          ${_py_build}/dustflow_plot ${_py_build}/dustflow_plot/views
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_dustflow_py} ${_py_build}/dustflow/
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_dustflow_files_py} ${_py_build}/dustflow/files/
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_dustflow_plot_py} ${_py_build}/dustflow_plot/
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_dustflow_plot_views_py}
          ${_py_build}/dustflow_plot/views/
  COMMAND ${CMAKE_COMMAND} -E touch ${_py_stamp}
  DEPENDS ${_dustflow_py} ${_dustflow_files_py} ${_dustflow_plot_py} ${_dustflow_plot_views_py}
  COMMENT "Python package dustflow in ${_py_build}")
add_custom_target(dustflow_python_sources DEPENDS ${_py_stamp})
add_dependencies(dustflow_python dustflow_python_sources)
install(TARGETS dustflow_python LIBRARY DESTINATION ${DUSTFLOW_PYTHON_SITE}/dustflow
  COMPONENT python)
install(FILES ${_dustflow_py} DESTINATION ${DUSTFLOW_PYTHON_SITE}/dustflow COMPONENT python)
install(FILES ${_dustflow_files_py} DESTINATION ${DUSTFLOW_PYTHON_SITE}/dustflow/files
  COMPONENT python)
install(FILES ${_dustflow_plot_py} DESTINATION ${DUSTFLOW_PYTHON_SITE}/dustflow_plot
  COMPONENT python)   # also in the component "plot" (CMakeLists.txt)
install(FILES ${_dustflow_plot_views_py} DESTINATION ${DUSTFLOW_PYTHON_SITE}/dustflow_plot/views
  COMPONENT python)
