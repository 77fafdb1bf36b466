"""Builds the documentation site with warnings as errors (docs/CMakeLists.txt runs it).

    build_docs.py --python /usr/bin/python3 --source docs --out build/docs

Checks first that Debian's Sphinx packages, the dustflow executable ($DUSTFLOW_BINARY) and the
Python package (on $PYTHONPATH) are there, and exits 1 naming what is missing (scripts/setup.sh
installs the packages; `cmake --build build --target docs` builds the rest). Then runs
`sphinx-build -b html -W --keep-going -n` into OUT/html (tutorials executed, docs/conf.py).
"""
import argparse
import importlib.util
import os
import shutil
import subprocess
import sys
import time

MODULES = {  # module -> Debian package
    "sphinx": "python3-sphinx",
    "myst_parser": "python3-myst-parser",
    "sphinx_rtd_theme": "python3-sphinx-rtd-theme",
    "nbsphinx": "python3-nbsphinx",
    "nbconvert": "jupyter-nbconvert",
    "ipykernel": "python3-ipykernel",
    "nbformat": "python3-nbformat",
}


def missing_requirements():
    missing = [f"{pkg} (module {mod})" for mod, pkg in MODULES.items()
               if importlib.util.find_spec(mod) is None]
    if shutil.which("pandoc") is None:  # nbsphinx converts the notebooks' Markdown with it
        missing.append("pandoc")
    binary = os.environ.get("DUSTFLOW_BINARY", "")
    if not (binary and os.access(binary, os.X_OK)):
        missing.append(f"the dustflow executable (DUSTFLOW_BINARY={binary!r})")
    if importlib.util.find_spec("dustflow") is None:
        missing.append("the Python package dustflow on PYTHONPATH (target dustflow_python)")
    return missing


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--python", default=sys.executable)
    ap.add_argument("--source", required=True)
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    missing = missing_requirements()
    if missing:
        print("docs: cannot build the documentation, missing: " + "; ".join(missing) +
              " (run scripts/setup.sh and build the targets dustflow and dustflow_python, or "
              "configure with -DDUSTFLOW_DOCS=OFF)", file=sys.stderr)
        return 1
    html = os.path.join(args.out, "html")
    cmd = [args.python, "-m", "sphinx", "-b", "html", "-W", "--keep-going", "-n", "-q", "-E",
           "-d", os.path.join(args.out, "doctrees"), args.source, html]
    start = time.monotonic()
    rc = subprocess.call(cmd)
    print(f"docs: sphinx-build exit {rc} in {time.monotonic() - start:.0f} s -> {html}")
    return rc


if __name__ == "__main__":
    sys.exit(main())
