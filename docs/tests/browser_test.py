"""Opens every page of the built documentation site in headless Chromium (docs/CMakeLists.txt).

    browser_test.py build/docs/html

Serves the site with `python3 -m http.server` on 127.0.0.1 (a free port) so that the search
works, then with selenium and /usr/bin/chromium, /usr/bin/chromedriver checks that every page
loads without a SEVERE console message, that every image on it has loaded
(naturalWidth > 0), and that search.html?q=Epstein lists results. Exit 1 names each failure;
a missing browser, driver or selenium is a failure too (Debian chromium chromium-driver
python3-selenium; scripts/setup.sh installs them).
"""
import contextlib
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request

CHROMIUM, CHROMEDRIVER = "/usr/bin/chromium", "/usr/bin/chromedriver"
SEARCH_WORD = "Epstein"


def free_port():
    with contextlib.closing(socket.socket(socket.AF_INET, socket.SOCK_STREAM)) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@contextlib.contextmanager
def http_server(root):
    port = free_port()
    proc = subprocess.Popen([sys.executable, "-m", "http.server", str(port), "--bind", "127.0.0.1",
                             "--directory", root], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    base = f"http://127.0.0.1:{port}/"
    try:
        for _ in range(100):
            try:
                urllib.request.urlopen(base + "index.html", timeout=1).close()
                break
            except OSError:
                time.sleep(0.1)
        else:
            raise RuntimeError(f"the HTTP server on {base} did not start")
        yield base
    finally:
        proc.terminate()
        proc.wait(timeout=10)


@contextlib.contextmanager
def chromium():
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    profile = tempfile.mkdtemp(prefix="dustflow-docs-chromium-")
    opts = webdriver.ChromeOptions()
    opts.binary_location = CHROMIUM
    for a in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
              "--disable-background-networking", "--disable-component-update", "--disable-sync",
              "--no-first-run", f"--user-data-dir={profile}"):
        opts.add_argument(a)
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=opts)
    driver.set_page_load_timeout(60)
    try:
        yield driver
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


def pages(root):
    out = []
    for d, dirs, files in os.walk(root):
        dirs[:] = [x for x in dirs if not x.startswith("_")]  # _static, _sources, _images
        out += [os.path.relpath(os.path.join(d, f), root) for f in files if f.endswith(".html")]
    return sorted(out)


def check_page(driver, url):
    """The failures of one page: SEVERE console messages and images that did not load."""
    driver.get(url)
    failures = [f"console: {e['message']}" for e in driver.get_log("browser")
                if e.get("level") == "SEVERE"]
    broken = driver.execute_script(
        "return Array.from(document.images).filter(i => !(i.complete && i.naturalWidth > 0))"
        ".map(i => i.getAttribute('src'));")
    failures += [f"image not loaded: {src}" for src in broken]
    return failures, driver.execute_script("return document.images.length;")


def check_search(driver, base, timeout_s=30):
    """The number of results search.html lists for SEARCH_WORD (0 after the timeout)."""
    driver.get(base + "search.html?q=" + SEARCH_WORD)
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        n = driver.execute_script(
            "return document.querySelectorAll('#search-results ul.search li').length;")
        if n:
            return n
        time.sleep(0.25)
    return 0


def main(argv):
    if len(argv) != 2 or not os.path.isfile(os.path.join(argv[1], "index.html")):
        print(f"usage: browser_test.py HTML_DIR (the built site; got {argv[1:]!r}, which holds "
              "no index.html: build it with `cmake --build build --target docs`)", file=sys.stderr)
        return 1
    missing = [p for p in (CHROMIUM, CHROMEDRIVER) if not os.access(p, os.X_OK)]
    try:
        import selenium  # noqa: F401
    except ImportError:
        missing.append("python3-selenium")
    if missing:
        print("browser_test: missing " + ", ".join(missing) + " (scripts/setup.sh installs "
              "chromium chromium-driver python3-selenium)", file=sys.stderr)
        return 1
    start, failures, images = time.monotonic(), [], 0
    names = pages(argv[1])
    with http_server(argv[1]) as base, chromium() as driver:
        for name in names:
            page_failures, n = check_page(driver, base + name)
            images += n
            failures += [f"{name}: {f}" for f in page_failures]
        hits = check_search(driver, base)
        if not hits:
            failures.append(f"search.html?q={SEARCH_WORD}: no results")
    for f in failures:
        print(f, file=sys.stderr)
    print(f"browser_test: {len(names)} pages, {images} images, search '{SEARCH_WORD}': {hits} "
          f"result(s), {len(failures)} failure(s), {time.monotonic() - start:.0f} s")
    return 1 if failures or not names else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
