"""The documentation sources name no path outside the repository (docs/CMakeLists.txt).

    check_sources.py REPO_ROOT     # exit 1 listing each file:line with an absolute home or
                                   # build-machine path, or a path into ../shared
    check_sources.py --self-test   # plants such lines in a scratch tree; fails unless found

Scanned: README.md, CHANGELOG.md, BENCHMARKS.md and every .md, .py and .ipynb under docs/
(except docs/tests/, which holds this check). Shell examples with /tmp or /usr/bin are fine.
"""
import os
import re
import sys
import tempfile

# The folders of a particular machine (spelled as classes, so that this file names none itself).
FORBIDDEN = re.compile(r"(/wor[k]/|/hom[e]/|/roo[t]/|\.\./shared\b)")
MACHINE_FOLDER = "/" + "work/"


def sources(root):
    out = [os.path.join(root, f) for f in ("README.md", "CHANGELOG.md", "BENCHMARKS.md")]
    docs = os.path.join(root, "docs")
    for d, dirs, files in os.walk(docs):
        dirs[:] = [x for x in dirs if x not in ("tests", "_build", "__pycache__")]
        out += [os.path.join(d, f) for f in files if f.endswith((".md", ".py", ".ipynb"))]
    return sorted(p for p in out if os.path.isfile(p))


def offending(root):
    hits = []
    for path in sources(root):
        with open(path, encoding="utf-8") as f:
            for n, line in enumerate(f, 1):
                if FORBIDDEN.search(line):
                    hits.append((os.path.relpath(path, root), n, line.strip()))
    return hits


def self_test():
    with tempfile.TemporaryDirectory() as d:
        os.makedirs(os.path.join(d, "docs", "tests"))
        with open(os.path.join(d, "README.md"), "w", encoding="utf-8") as f:
            f.write("run /usr/bin/python3 -o /tmp/x.nc\nsee " + MACHINE_FOLDER + "main/inputs\n")
        with open(os.path.join(d, "docs", "page.md"), "w", encoding="utf-8") as f:
            f.write("reads ../shared/data/optical/x.lnk\n")
        with open(os.path.join(d, "docs", "tests", "t.py"), "w", encoding="utf-8") as f:
            f.write(repr(MACHINE_FOLDER) + "  # ignored\n")
        found = [(p, n) for p, n, _ in offending(d)]
        expected = [("README.md", 2), (os.path.join("docs", "page.md"), 1)]
        if found != expected:
            print(f"check_sources self-test: found {found}, expected {expected}", file=sys.stderr)
            return 1
    print("check_sources self-test: the two planted paths were reported")
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) != 2 or not os.path.isfile(os.path.join(argv[1], "README.md")):
        print(f"usage: check_sources.py REPO_ROOT | --self-test (got {argv[1:]!r})",
              file=sys.stderr)
        return 2
    hits = offending(argv[1])
    for path, n, line in hits:
        print(f"{path}:{n}: a path outside the repository: {line}", file=sys.stderr)
    print(f"check_sources: {len(sources(argv[1]))} files, {len(hits)} line(s) with such paths")
    return 1 if hits else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
