#!/usr/bin/python3
"""The module include graph of docs/architecture.md, checked on include/ and src/.

Usage: include_graph.py REPO_ROOT     scans REPO_ROOT/include/dustflow/<m>/ and REPO_ROOT/src/<m>/;
                                      exit 0 when every include follows the module map, else 1
                                      with one line per forbidden include (file:line, include).
       include_graph.py --self-test   runs the check on a small tree holding one upward include,
                                      one SUNDIALS include outside numerics and one <thread>
                                      outside the thread pool, and fails unless all are reported.
"""
import os
import re
import sys
import tempfile

# Module -> modules it may include directly (docs/architecture.md "Module map"). Written out in
# full (no transitive closure) so that every allowed edge is visible here.
ALLOWED = {
    "core": set(),
    "config": {"core"},
    "numerics": {"core", "config"},
    "io": {"core", "config", "numerics"},
    "optics": {"core", "config", "numerics"},
    "physics": {"core", "config", "numerics", "optics", "io"},
    "radiative_transfer": {"core", "config", "numerics", "optics", "physics"},
    "engine": {"core", "config", "numerics", "io", "optics", "physics", "radiative_transfer"},
    "cli": {"core", "config", "numerics", "io", "optics", "physics", "radiative_transfer",
            "engine"},
}
# Edges limited to some headers: physics reads io's plain data (the PLUTO grid, the opened MHD
# series, the radiation-field table) and never io's readers or writers of files.
ONLY_HEADERS = {
    ("physics", "io"): {"mhd_series.h", "pluto_reader.h", "radiation_field_table.h"},
}
# Headers outside the modules that every module may include (generated at configure time).
PROJECT_WIDE = {"dustflow/version.h"}
# SUNDIALS headers: only the numerics wrappers include them (docs/contributing.md "Development").
SUNDIALS = re.compile(r"#\s*include\s*<(cvode|cvodes|sundials|nvector|sunmatrix|sunlinsol)/")
INCLUDE = re.compile(r'#\s*include\s*"([^"]+)"')
# Threads: only the thread pool starts them (docs/architecture.md "Threads").
THREADS = re.compile(r"#\s*include\s*<(thread|future)>")
THREAD_POOL = os.path.join("src", "core", "thread_pool.cpp")


def module_files(root):
    """(module, path) for every source and header of include/dustflow/<m>/ and src/<m>/."""
    for base in (os.path.join(root, "include", "dustflow"), os.path.join(root, "src")):
        if not os.path.isdir(base):
            continue
        for module in sorted(os.listdir(base)):
            top = os.path.join(base, module)
            if not os.path.isdir(top):
                continue
            for dirpath, _, names in os.walk(top):
                for name in sorted(names):
                    if name.endswith((".h", ".hpp", ".cpp", ".cc")):
                        yield module, os.path.join(dirpath, name)


def target_module(root, path, included):
    """The module an include names, or None for a project-wide header."""
    if included in PROJECT_WIDE:
        return None
    m = re.match(r"dustflow/([a-z_0-9]+)/", included)
    if m:
        return m.group(1)
    # A relative include: the module of the file it resolves to (same folder when it exists).
    resolved = os.path.normpath(os.path.join(os.path.dirname(path), included))
    rel = os.path.relpath(resolved, root).split(os.sep)
    if len(rel) >= 3 and rel[0] == "include" and rel[1] == "dustflow":
        return rel[2]
    if len(rel) >= 2 and rel[0] == "src":
        return rel[1]
    return "(outside include/ and src/: " + included + ")"


def check_file(root, module, path):
    """Forbidden includes of one file, as messages."""
    problems = []
    rel = os.path.relpath(path, root)
    with open(path, encoding="utf-8", errors="replace") as f:
        for number, line in enumerate(f, start=1):
            if SUNDIALS.search(line) and module != "numerics":
                problems.append(f"{rel}:{number}: {line.strip()}: only numerics includes "
                                "SUNDIALS headers")
                continue
            if THREADS.search(line) and rel != THREAD_POOL:
                problems.append(f"{rel}:{number}: {line.strip()}: only {THREAD_POOL} starts "
                                "threads (use dustflow/core/thread_pool.h)")
                continue
            m = INCLUDE.search(line)
            if not m:
                continue
            target = target_module(root, path, m.group(1))
            if target is None or target == module:
                continue
            allowed = ALLOWED[module]
            if target not in allowed:
                problems.append(f"{rel}:{number}: {line.strip()}: {module} may not include "
                                f"{target} (allowed: {', '.join(sorted(allowed)) or 'none'})")
                continue
            headers = ONLY_HEADERS.get((module, target))
            if headers is not None and os.path.basename(m.group(1)) not in headers:
                problems.append(f"{rel}:{number}: {line.strip()}: {module} may include only "
                                f"{target}'s {', '.join(sorted(headers))}")
    return problems


def check(root):
    problems = []
    for module, path in module_files(root):
        if module not in ALLOWED:
            problems.append(f"{os.path.relpath(path, root)}: module '{module}' is not in the "
                            "module map (tests/architecture/include_graph.py, "
                            "docs/architecture.md)")
            continue
        problems.extend(check_file(root, module, path))
    return problems


def self_test():
    with tempfile.TemporaryDirectory() as root:
        files = {
            "include/dustflow/physics/a.h": '#include "dustflow/engine/b.h"\n',
            "include/dustflow/physics/c.h": '#include "dustflow/io/radiation_field_reader.h"\n',
            "src/io/d.cpp": "#include <cvode/cvode.h>\n",
            "src/engine/e.cpp": '#include "dustflow/physics/a.h"\n',
            "src/physics/f.cpp": "#include <thread>\n",
            "src/core/thread_pool.cpp": "#include <thread>\n",
        }
        for name, text in files.items():
            os.makedirs(os.path.dirname(os.path.join(root, name)), exist_ok=True)
            with open(os.path.join(root, name), "w") as f:
                f.write(text)
        problems = check(root)
    expected = ["include/dustflow/physics/a.h:1: ", "include/dustflow/physics/c.h:1: ",
                "src/io/d.cpp:1: ", "src/physics/f.cpp:1: "]
    found = [e for e in expected if any(p.startswith(e) for p in problems)]
    if found != expected or len(problems) != len(expected):
        print("include_graph self-test: expected reports for " + ", ".join(expected) +
              "; got:\n  " + "\n  ".join(problems))
        return 1
    print("include_graph self-test: the four planted violations are reported")
    return 0


def main(argv):
    if len(argv) == 2 and argv[1] == "--self-test":
        return self_test()
    if len(argv) != 2 or not os.path.isdir(os.path.join(argv[1], "src")):
        print("usage: include_graph.py REPO_ROOT | --self-test (REPO_ROOT holds src/ and "
              "include/)", file=sys.stderr)
        return 2
    problems = check(argv[1])
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} include(s) against the module map of docs/architecture.md")
        return 1
    print("every include of include/ and src/ follows the module map of docs/architecture.md")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
