# The documentation site (Sphinx, MyST Markdown, nbsphinx; docs/conf.py):
#   cmake --build build --target docs        -> build/docs/html
#   ctest --test-dir build -L docs           -> the build with warnings as errors, every internal
#                                               link, no path outside the repository in the
#                                               sources, and every page in headless Chromium
# Debian packages (scripts/setup.sh): python3-sphinx python3-myst-parser python3-sphinx-rtd-theme
# python3-nbsphinx jupyter-nbconvert python3-ipykernel python3-nbformat; for the browser test
# chromium chromium-driver python3-selenium. Without them the target and the tests fail, naming
# what is missing; -DDUSTFLOW_DOCS=OFF leaves the site out.
set(DUSTFLOW_DOCS_PYTHON /usr/bin/python3 CACHE FILEPATH "Python that runs Sphinx for the docs")
set(_docs_src ${CMAKE_CURRENT_SOURCE_DIR})
set(_docs_out ${CMAKE_BINARY_DIR}/docs)
set(_docs_tools ${_docs_src}/tests)

# What the build needs, checked when it runs (so a missing package fails the target and the
# tests with its name, and a configure without them still works for the rest of the project).
set(_docs_env
  PYTHONPATH=${CMAKE_BINARY_DIR}/python
  DUSTFLOW_BINARY=$<TARGET_FILE:dustflow>
  PYDEVD_DISABLE_FILE_VALIDATION=1)  # the kernel's debugger note on frozen modules
set(_sphinx_command
  ${CMAKE_COMMAND} -E env ${_docs_env}
  ${DUSTFLOW_DOCS_PYTHON} ${_docs_tools}/build_docs.py
    --python ${DUSTFLOW_DOCS_PYTHON} --source ${_docs_src} --out ${_docs_out})

add_custom_target(docs
  COMMAND ${_sphinx_command}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  COMMENT "Documentation site in ${_docs_out}/html"
  USES_TERMINAL)
add_dependencies(docs dustflow)
if(TARGET dustflow_python)
  add_dependencies(docs dustflow_python)
endif()

if(DUSTFLOW_BUILD_TESTS)
  # docs_build: warnings are errors (-W --keep-going -n), the tutorials are executed.
  add_test(NAME docs_build COMMAND ${_sphinx_command} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(docs_build PROPERTIES LABELS docs TIMEOUT 900 FIXTURES_SETUP docs_html)
  # docs_links: every internal href and its #anchor exists; --self-test plants broken ones.
  add_test(NAME docs_links
    COMMAND ${DUSTFLOW_DOCS_PYTHON} ${_docs_tools}/check_links.py ${_docs_out}/html)
  add_test(NAME docs_links_reports_broken
    COMMAND ${DUSTFLOW_DOCS_PYTHON} ${_docs_tools}/check_links.py --self-test)
  # docs_sources: README, CHANGELOG, BENCHMARKS and docs/ name no path outside the repository.
  add_test(NAME docs_sources
    COMMAND ${DUSTFLOW_DOCS_PYTHON} ${_docs_tools}/check_sources.py ${CMAKE_SOURCE_DIR})
  add_test(NAME docs_sources_reports_paths
    COMMAND ${DUSTFLOW_DOCS_PYTHON} ${_docs_tools}/check_sources.py --self-test)
  set_tests_properties(docs_sources docs_sources_reports_paths PROPERTIES LABELS docs TIMEOUT 60)
  # docs_browser: every page in headless Chromium over HTTP (console, images, search).
  add_test(NAME docs_browser
    COMMAND ${DUSTFLOW_DOCS_PYTHON} ${_docs_tools}/browser_test.py ${_docs_out}/html)
  set_tests_properties(docs_links PROPERTIES LABELS docs TIMEOUT 120 FIXTURES_REQUIRED docs_html)
  set_tests_properties(docs_links_reports_broken PROPERTIES LABELS docs TIMEOUT 60)
  set_tests_properties(docs_browser PROPERTIES LABELS docs TIMEOUT 600
    FIXTURES_REQUIRED docs_html RUN_SERIAL ON)
endif()
