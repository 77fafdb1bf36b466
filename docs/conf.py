# Sphinx configuration of the dustflow documentation (MyST Markdown, nbsphinx tutorials).
# Built by `cmake --build build --target docs` into build/docs/html (docs/CMakeLists.txt), which
# sets DUSTFLOW_BINARY (the dustflow executable, for the configuration reference) and PYTHONPATH
# (the build tree's Python package, for the API reference and the tutorials).
import os
import pathlib
import subprocess

project = "dustflow"
author = "the dustflow authors"
copyright = "2026, the dustflow authors"
release = "0.1.0"

extensions = [
    "myst_parser",
    "nbsphinx",
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
]
source_suffix = {".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "**.ipynb_checkpoints", "tests", "CMakeLists.txt"]

myst_enable_extensions = ["colon_fence", "deflist"]
myst_heading_anchors = 4          # links to headings: page.md#a-heading
suppress_warnings = []

# The tutorials run at every build, from the repository root (each notebook's first cell).
nbsphinx_execute = "always"
nbsphinx_timeout = 120            # seconds per cell; each notebook takes well under a minute
nbsphinx_allow_errors = False
# The site is self-contained (it is tested offline): no require.js (needed by widgets only) and
# no MathJax from a CDN; the pages write their formulas in Unicode.
nbsphinx_requirejs_path = ""
nbsphinx_assume_equations = False

autodoc_member_order = "bysource"
autodoc_typehints = "none"
napoleon_google_docstring = False
napoleon_numpy_docstring = True
nitpicky = True
# Types named in the docstrings that are not part of this documentation.
nitpick_ignore_regex = [
    (r"py:.*", r"(xarray|pandas|numpy|np|os|pathlib)\..*"),
    (r"py:.*", r"(str|int|float|bool|dict|list|tuple|None|callable|path-like|optional|array|"
               r"array-like|sequence|mapping|Path|ValueError|RuntimeError)"),
]

html_theme = "sphinx_rtd_theme"
html_title = "dustflow"
html_static_path = ["_static"]
html_favicon = "_static/favicon.png"
html_css_files = ["dustflow.css"]
html_theme_options = {"navigation_depth": 3}

_here = pathlib.Path(__file__).resolve().parent
KEYS_MARKER = "<!-- generated: dustflow check --keys -->"


def _dustflow_binary():
    path = os.environ.get("DUSTFLOW_BINARY") or str(_here.parent / "build" / "dustflow")
    if not os.access(path, os.X_OK):
        raise RuntimeError(f"docs: the dustflow executable {path!r} is missing; build it first "
                           "(cmake --build build --target docs does) or set DUSTFLOW_BINARY")
    return path


def _insert_key_reference(app, docname, source):
    """Replaces the marker of docs/configuration.md by `dustflow check --keys` output."""
    if KEYS_MARKER not in source[0]:
        return
    reference = subprocess.run([_dustflow_binary(), "check", "--keys", "--format", "markdown"],
                               check=True, capture_output=True, text=True).stdout
    source[0] = source[0].replace(KEYS_MARKER, reference)


def setup(app):
    app.connect("source-read", _insert_key_reference)
