"""Every internal link of the built documentation site resolves (docs/CMakeLists.txt).

    check_links.py build/docs/html     # exit 1 listing each broken href/src and #anchor
    check_links.py --self-test         # plants broken links in a scratch site; fails unless found

An internal link is an href or src without a scheme: its file must exist under the site and,
for an .html target with a #fragment, the target must hold an element with that id (or name).
"""
import html.parser
import os
import sys
import tempfile
import urllib.parse


class _Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.ids, self.links = set(), []

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        for key in ("id", "name"):
            if a.get(key):
                self.ids.add(a[key])
        for key in ("href", "src"):
            if a.get(key) is not None and not (tag == "a" and key == "src"):
                self.links.append((tag, key, a[key], self.getpos()[0]))


def _parse(path):
    page = _Page()
    with open(path, encoding="utf-8") as f:
        page.feed(f.read())
    return page


def _is_internal(url):
    parts = urllib.parse.urlsplit(url)
    return not (parts.scheme or parts.netloc or url.startswith(("mailto:", "javascript:", "data:")))


def broken_links(root):
    """(page, line, url, why) of every internal link that does not resolve."""
    pages = {}
    for d, _, files in os.walk(root):
        for name in files:
            if name.endswith(".html"):
                path = os.path.normpath(os.path.join(d, name))
                pages[path] = _parse(path)
    broken = []
    for path, page in sorted(pages.items()):
        for _tag, _key, url, line in page.links:
            if not url or not _is_internal(url):
                continue
            parts = urllib.parse.urlsplit(url)
            target = path if not parts.path else os.path.normpath(
                os.path.join(os.path.dirname(path), urllib.parse.unquote(parts.path)))
            rel = os.path.relpath(path, root)
            if not os.path.exists(target):
                broken.append((rel, line, url, "no such file"))
            elif parts.fragment and target.endswith(".html"):
                ids = pages[target].ids if target in pages else _parse(target).ids
                if urllib.parse.unquote(parts.fragment) not in ids:
                    broken.append((rel, line, url, "no such anchor"))
    return broken, len(pages)


def self_test():
    with tempfile.TemporaryDirectory() as d:
        with open(os.path.join(d, "a.html"), "w", encoding="utf-8") as f:
            f.write('<html><body><h1 id="top">A</h1>'
                    '<a href="b.html#here">good</a> <a href="#top">good</a>'
                    '<a href="https://example.org/x">external</a>'
                    '<a href="b.html#nowhere">bad anchor</a> <a href="missing.html">bad page</a>'
                    '<img src="img/missing.png"></body></html>')
        with open(os.path.join(d, "b.html"), "w", encoding="utf-8") as f:
            f.write('<html><body><p id="here">B</p><a href="a.html#gone">bad</a></body></html>')
        broken, _ = broken_links(d)
        found = sorted((page, url) for page, _line, url, _why in broken)
        expected = sorted([("a.html", "b.html#nowhere"), ("a.html", "missing.html"),
                           ("a.html", "img/missing.png"), ("b.html", "a.html#gone")])
        if found != expected:
            print(f"check_links self-test: found {found}, expected {expected}", file=sys.stderr)
            return 1
    print("check_links self-test: the four planted broken links were reported")
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) != 2 or not os.path.isdir(argv[1]):
        print("usage: check_links.py HTML_DIR | --self-test (HTML_DIR: the built site, "
              f"got {argv[1:]!r})", file=sys.stderr)
        return 2
    broken, n = broken_links(argv[1])
    for page, line, url, why in broken:
        print(f"{page}:{line}: {url}: {why}", file=sys.stderr)
    if n == 0:
        print(f"check_links: no .html page under {argv[1]}", file=sys.stderr)
        return 1
    print(f"check_links: {n} pages, {len(broken)} broken internal link(s)")
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
