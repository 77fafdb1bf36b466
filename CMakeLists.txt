cmake_minimum_required(VERSION 3.18)
project(dustflow VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DUSTFLOW_BUILD_TESTS "Build the unit tests and validation cases" ON)
# Sanitizer build (docs/reliability.md): ASan + UBSan on every target, e.g.
#   cmake --preset asan   (CMakePresets.json)   or   cmake -DDUSTFLOW_SANITIZE=ON ...
option(DUSTFLOW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(DUSTFLOW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer harnesses (tests/fuzz/, clang only; tests/fuzz/run.sh builds and runs them).
option(DUSTFLOW_FUZZ "Build the libFuzzer harnesses of tests/fuzz (needs clang)" OFF)
if(DUSTFLOW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DUSTFLOW_FUZZ=ON needs clang (CC=clang CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# SUNDIALS: the project's optimised build in .deps/sundials (scripts/build_sundials.sh; README
# "Performance": Debian's libraries are compiled without optimisation) when it is there, else the
# system libraries. The configure step runs the script (a no-op when its stamp is current).
set(DUSTFLOW_SUNDIALS_DEFAULT_PREFIX "${CMAKE_SOURCE_DIR}/.deps/sundials")
set(DUSTFLOW_SUNDIALS_PREFIX "${DUSTFLOW_SUNDIALS_DEFAULT_PREFIX}" CACHE PATH
  "Prefix of an optimised SUNDIALS build (used when it holds lib/cmake/sundials)")
option(DUSTFLOW_BUILD_SUNDIALS "Build SUNDIALS into .deps/sundials at configure time if needed" ON)
if(DUSTFLOW_BUILD_SUNDIALS AND DUSTFLOW_SUNDIALS_PREFIX STREQUAL DUSTFLOW_SUNDIALS_DEFAULT_PREFIX)
  execute_process(COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/build_sundials.sh
    RESULT_VARIABLE _sundials_build_rc)
endif()
set(_sundials_config "${DUSTFLOW_SUNDIALS_PREFIX}/lib/cmake/sundials")
if(EXISTS "${_sundials_config}/SUNDIALSConfig.cmake")
  set(SUNDIALS_DIR "${_sundials_config}" CACHE PATH "SUNDIALS CMake package" FORCE)
  set(DUSTFLOW_SUNDIALS_BUILD "project build")
  if(EXISTS "${DUSTFLOW_SUNDIALS_PREFIX}/dustflow-build.stamp")
    file(READ "${DUSTFLOW_SUNDIALS_PREFIX}/dustflow-build.stamp" _stamp)
    string(REGEX MATCH "flags=.* components" _flags "${_stamp}")
    string(REGEX REPLACE "flags=| -DNDEBUG| components" "" _flags "${_flags}")
    string(REGEX MATCH "version=[^ ]*" _deb "${_stamp}")
    string(REPLACE "version=" "" _deb "${_deb}")
    set(DUSTFLOW_SUNDIALS_BUILD "project build, ${_flags}, static, Debian source ${_deb}")
  endif()
else()
  if(SUNDIALS_DIR AND SUNDIALS_DIR MATCHES "^${DUSTFLOW_SUNDIALS_PREFIX}")
    unset(SUNDIALS_DIR CACHE)
  endif()
  message(WARNING "SUNDIALS: no optimised build in ${DUSTFLOW_SUNDIALS_PREFIX}; using the "
    "system libraries (Debian's are unoptimised, about 2x slower; see scripts/build_sundials.sh)")
  set(DUSTFLOW_SUNDIALS_BUILD "system library, Debian build")
endif()
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode arkode nvecserial sunmatrixdense sunlinsoldense
  sunmatrixsparse sunlinsolklu)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(netCDF REQUIRED)
find_package(tomlplusplus QUIET)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
option(DUSTFLOW_WITH_MPI "Distribute grains over MPI ranks (OpenMPI) under mpirun" ON)
if(DUSTFLOW_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(NOT tomlplusplus_FOUND)
  find_path(TOMLPP_INCLUDE toml++/toml.h REQUIRED)
  add_library(tomlplusplus_tomlplusplus INTERFACE)
  target_include_directories(tomlplusplus_tomlplusplus INTERFACE ${TOMLPP_INCLUDE})
  add_library(tomlplusplus::tomlplusplus ALIAS tomlplusplus_tomlplusplus)
endif()

# Version string with the git SHA (dustflow --version).
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE DUSTFLOW_GIT_SHA
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT DUSTFLOW_GIT_SHA)
  set(DUSTFLOW_GIT_SHA "unknown")
endif()
message(STATUS "SUNDIALS ${SUNDIALS_VERSION} (${DUSTFLOW_SUNDIALS_BUILD}) from ${SUNDIALS_DIR}")
configure_file(cmake/version.h.in ${CMAKE_BINARY_DIR}/generated/dustflow/version.h @ONLY)

# The library: every module under src/<module>/ except the CLI entry point.
file(GLOB_RECURSE DUSTFLOW_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
list(FILTER DUSTFLOW_LIB_SOURCES EXCLUDE REGEX ".*/src/cli/main\\.cpp$")
add_library(dustflow_lib STATIC ${DUSTFLOW_LIB_SOURCES})
target_include_directories(dustflow_lib PUBLIC ${CMAKE_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(dustflow_lib PUBLIC
  SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
  SUNDIALS::sunmatrixsparse SUNDIALS::sunlinsolklu
  Eigen3::Eigen netCDF::netcdf tomlplusplus::tomlplusplus CLI11::CLI11 Threads::Threads)
target_compile_options(dustflow_lib PRIVATE -Wall -Wextra)
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/cli/commands.cpp
  PROPERTIES COMPILE_DEFINITIONS DUSTFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The data folder of a build that is not installed (data/optical/: measured optical constants).
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/config/data_files.cpp
  PROPERTIES COMPILE_DEFINITIONS DUSTFLOW_SOURCE_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
if(DUSTFLOW_WITH_MPI AND MPI_CXX_FOUND)
  target_link_libraries(dustflow_lib PUBLIC MPI::MPI_CXX)
  set_source_files_properties(${CMAKE_SOURCE_DIR}/src/core/process_group.cpp
    PROPERTIES COMPILE_DEFINITIONS DUSTFLOW_WITH_MPI)
endif()

add_executable(dustflow src/cli/main.cpp)
target_link_libraries(dustflow PRIVATE dustflow_lib)
target_compile_options(dustflow PRIVATE -Wall -Wextra)

# cmake --install build --prefix P: P/bin/dustflow and dustflow-plot, the Python packages
# dustflow_plot and dustflow (when built) in P/${DUSTFLOW_PYTHON_SITE}, README.md and docs/ in
# P/share/doc/dustflow (docs/contributing.md).
set(DUSTFLOW_PYTHON_SITE "lib/dustflow/python" CACHE PATH
    "Where cmake --install puts the Python packages (relative: under the install prefix)")
install(TARGETS dustflow RUNTIME DESTINATION bin COMPONENT cli)
install(PROGRAMS ${CMAKE_SOURCE_DIR}/python/dustflow-plot DESTINATION bin COMPONENT plot)
file(GLOB _dustflow_plot_py CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/dustflow_plot/*.py)
install(FILES ${_dustflow_plot_py} DESTINATION ${DUSTFLOW_PYTHON_SITE}/dustflow_plot
  COMPONENT plot)
file(GLOB _dustflow_plot_views_py CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/python/dustflow_plot/views/*.py)
install(FILES ${_dustflow_plot_views_py} DESTINATION ${DUSTFLOW_PYTHON_SITE}/dustflow_plot/views
  COMPONENT plot)
# dustflow_plot reads the files through the Python core's readers (dustflow.files): the core's
# pure-Python modules come along (without the compiled engine, which the component "python" adds).
file(GLOB _dustflow_core_py CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/dustflow/*.py)
install(FILES ${_dustflow_core_py} DESTINATION ${DUSTFLOW_PYTHON_SITE}/dustflow COMPONENT plot)
file(GLOB _dustflow_files_py CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/python/dustflow/files/*.py)
install(FILES ${_dustflow_files_py} DESTINATION ${DUSTFLOW_PYTHON_SITE}/dustflow/files
  COMPONENT plot)
# The bash completion, generated by the installed binary's hidden `dustflow completion`.
install(CODE "
  set(_dir \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/share/bash-completion/completions\")
  file(MAKE_DIRECTORY \"\${_dir}\")
  execute_process(COMMAND \"$<TARGET_FILE:dustflow>\" completion OUTPUT_FILE \"\${_dir}/dustflow\"
                  RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR \"dustflow completion failed: \${_rc}\")
  endif()
  message(STATUS \"Installing: \${_dir}/dustflow\")" COMPONENT cli)
install(FILES ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/CHANGELOG.md ${CMAKE_SOURCE_DIR}/BENCHMARKS.md
  DESTINATION share/doc/dustflow COMPONENT doc)  # the README links both
install(DIRECTORY ${CMAKE_SOURCE_DIR}/docs/ DESTINATION share/doc/dustflow/docs COMPONENT doc)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/data/ DESTINATION share/dustflow/data COMPONENT data)

include(${CMAKE_SOURCE_DIR}/python/dustflow_module.cmake)

if(DUSTFLOW_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# scripts/add_content_digest.cpp records the content digest in field files written before
# dustflow recorded one (the shipped inputs/herbig_ae_rim_field*.nc); built only on request.
add_executable(add_content_digest EXCLUDE_FROM_ALL scripts/add_content_digest.cpp)
target_link_libraries(add_content_digest PRIVATE dustflow_lib)

# Benchmarks (bench/run.sh, docs/performance.md): not built by default and not tests.
if(EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

if(DUSTFLOW_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB_RECURSE DUSTFLOW_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
  list(FILTER DUSTFLOW_TEST_SOURCES EXCLUDE REGEX ".*/tests/fuzz/.*")  # libFuzzer harnesses
  list(FILTER DUSTFLOW_TEST_SOURCES EXCLUDE REGEX ".*/tests/io/cf_conventions_test\\.cpp$")
  add_executable(dustflow_tests ${DUSTFLOW_TEST_SOURCES})
  target_link_libraries(dustflow_tests PRIVATE dustflow_lib GTest::gtest GTest::gtest_main)
  target_compile_definitions(dustflow_tests PRIVATE
    DUSTFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    DUSTFLOW_BINARY="$<TARGET_FILE:dustflow>"
    DUSTFLOW_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
  add_dependencies(dustflow_tests dustflow)
  gtest_discover_tests(dustflow_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  # The module include graph (label "architecture"; docs/architecture.md): every include of
  # include/ and src/ follows the module map, and the check reports planted violations.
  set(DUSTFLOW_ARCHITECTURE_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python 3 interpreter for the include-graph check")
  add_test(NAME include_graph COMMAND ${DUSTFLOW_ARCHITECTURE_PYTHON}
    ${CMAKE_SOURCE_DIR}/tests/architecture/include_graph.py ${CMAKE_SOURCE_DIR})
  add_test(NAME include_graph_reports_violations COMMAND ${DUSTFLOW_ARCHITECTURE_PYTHON}
    ${CMAKE_SOURCE_DIR}/tests/architecture/include_graph.py --self-test)
  set_tests_properties(include_graph include_graph_reports_violations PROPERTIES
    LABELS architecture)
  # The measured optical constants in data/optical/: checksums and spot values (label "unit").
  add_test(NAME optical_tables COMMAND ${DUSTFLOW_ARCHITECTURE_PYTHON} -m unittest -v
    test_optical_tables WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/tests/data)
  set_tests_properties(optical_tables PROPERTIES LABELS unit)
  # scripts/skip_summary.py, which counts the skipped tests of scripts/run_tests.sh.
  add_test(NAME skip_summary COMMAND ${DUSTFLOW_ARCHITECTURE_PYTHON} -m unittest -v
    test_skip_summary WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/tests/scripts)
  set_tests_properties(skip_summary PROPERTIES LABELS unit)
  # scripts/rim_figure.py, the figure of a sublimation rim (label "plot").
  add_test(NAME rim_figure COMMAND ${DUSTFLOW_ARCHITECTURE_PYTHON} -m unittest -v
    test_rim_figure WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/tests/scripts)
  set_tests_properties(rim_figure PROPERTIES LABELS plot)
  # bench/radmc3d_side_by_side.py, the comparison with RADMC-3D 2.0 (label "unit"): its input
  # files, Mie routine and report, with a stand-in radmc3d; RADMC-3D itself is not needed.
  add_test(NAME radmc3d_side_by_side COMMAND ${DUSTFLOW_ARCHITECTURE_PYTHON} -m unittest -v
    test_radmc3d_side_by_side WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/tests/scripts)
  set_tests_properties(radmc3d_side_by_side PROPERTIES LABELS unit)
  # The PLUTO reader and writer compile without a -Wall -Wextra warning (label "unit"): the
  # warnings are errors here, so a new one fails a test and not only prints in the build.
  add_test(NAME pluto_io_compiles_without_warnings
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -Wall -Wextra -Werror
                   -I${CMAKE_SOURCE_DIR}/include
                   ${CMAKE_SOURCE_DIR}/src/io/pluto_grid.cpp
                   ${CMAKE_SOURCE_DIR}/src/io/pluto_output_list.cpp
                   ${CMAKE_SOURCE_DIR}/src/io/pluto_dump.cpp
                   ${CMAKE_SOURCE_DIR}/src/io/pluto_writer.cpp)
  set_tests_properties(pluto_io_compiles_without_warnings PROPERTIES LABELS unit TIMEOUT 120)
  # CF conformance of every output kind (label "cf"): units parsed with UDUNITS-2 (ut_parse).
  find_path(UDUNITS2_INCLUDE_DIR udunits2.h PATH_SUFFIXES udunits2)
  find_library(UDUNITS2_LIBRARY udunits2)
  if(NOT UDUNITS2_INCLUDE_DIR OR NOT UDUNITS2_LIBRARY)
    message(FATAL_ERROR "UDUNITS-2 not found (Debian libudunits2-dev; run scripts/setup.sh)")
  endif()
  add_executable(dustflow_cf_tests ${CMAKE_SOURCE_DIR}/tests/io/cf_conventions_test.cpp)
  target_include_directories(dustflow_cf_tests PRIVATE ${UDUNITS2_INCLUDE_DIR})
  target_link_libraries(dustflow_cf_tests PRIVATE ${UDUNITS2_LIBRARY} netCDF::netcdf
    GTest::gtest GTest::gtest_main)
  target_compile_definitions(dustflow_cf_tests PRIVATE
    DUSTFLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    DUSTFLOW_BINARY="$<TARGET_FILE:dustflow>"
    DUSTFLOW_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
  add_dependencies(dustflow_cf_tests dustflow)
  gtest_discover_tests(dustflow_cf_tests PROPERTIES LABELS cf DISCOVERY_TIMEOUT 60)
  # cmake --install into a temporary prefix and the installed programs (docs/contributing.md).
  # An absolute DUSTFLOW_PYTHON_SITE (e.g. the user site-packages) is outside any prefix: the
  # test would install the Python packages there, so it is not registered.
  if(IS_ABSOLUTE "${DUSTFLOW_PYTHON_SITE}")
    message(STATUS "install_prefix test not registered: DUSTFLOW_PYTHON_SITE is absolute "
                   "(${DUSTFLOW_PYTHON_SITE}) and would be written by it")
  else()
    add_test(NAME install_prefix
             COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                     -DPREFIX=${CMAKE_BINARY_DIR}/install_prefix_test
                     -P ${CMAKE_SOURCE_DIR}/tests/install/install_prefix.cmake)
    set_tests_properties(install_prefix PROPERTIES LABELS unit TIMEOUT 120)
  endif()
  if(EXISTS ${CMAKE_SOURCE_DIR}/validation/CMakeLists.txt)
    add_subdirectory(validation)
  endif()
  if(EXISTS ${CMAKE_SOURCE_DIR}/python/CMakeLists.txt)
    add_subdirectory(python)
  endif()
endif()

# The documentation site (docs/CMakeLists.txt): target `docs`, CTest label `docs`.
option(DUSTFLOW_DOCS "Build target docs (the Sphinx site in build/docs/html) and its tests" ON)
if(DUSTFLOW_DOCS)
  add_subdirectory(docs)
endif()
