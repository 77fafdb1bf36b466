"""The measured optical constants shipped in data/optical/: each table is the published one
(its SHA-256 as listed in data/optical/README.md), with its header and a few rows checked
against the published values (Dorschner et al. 1995, A&A 300, 503; Draine 2003, ApJ 598, 1017)."""
import hashlib
import os
import re
import unittest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
OPTICAL = os.path.join(ROOT, "data", "optical")

# file: (SHA-256, rows, density [g cm-3], {wavelength [um]: (n, k)})
TABLES = {
    "ol-mg50-Dorschner1995.lnk": (
        "bdba820bff67b200905647754bcda04ff8a3245eae5226cecedf0d028cc01bd5", 109, 3.71,
        {0.2: (1.639, 0.2527), 0.55: (1.75811, 0.084417), 10.0: (1.38578, 0.858723),
         500.0: (3.1, 0.058)}),
    "ol-mg40-Dorschner1995.lnk": (
        "f701116e30ba403f663b0474984af6854881d41422dd2c87373a315f41a8937b", 109, 3.71,
        {0.2: (1.718, 0.2792), 0.55: (1.81111, 0.089232), 500.0: (3.13, 0.054)}),
    "astrosil-Draine2003.lnk": (
        "89509ccd1a9529745a50f2b5beef3d95303cbd30b4e5f82aa4f8e050eb05dbe2", 837, 3.3,
        {6.1992e-05: (0.9999981, 1.783e-08), 9.99871: (1.3701, 0.9391),
         1.23984e5: (3.435, 1.119e-3)}),
}


def read_table(path):
    """(header numbers, rows) of a .lnk file: comment lines start with '#', '!' or '*'."""
    header, rows = None, []
    with open(path) as f:
        for line in f:
            text = line.strip()
            if not text or text[0] in "#!*":
                continue
            numbers = [float(x) for x in text.split()]
            if header is None and len(numbers) == 2:
                header = numbers
            else:
                rows.append(numbers)
    return header, rows


class OpticalTables(unittest.TestCase):
    def test_each_table_is_the_published_one(self):
        for name, (sha, _, _, _) in TABLES.items():
            with open(os.path.join(OPTICAL, name), "rb") as f:
                self.assertEqual(hashlib.sha256(f.read()).hexdigest(), sha, name)

    def test_headers_rows_and_spot_values(self):
        for name, (_, count, density, spots) in TABLES.items():
            header, rows = read_table(os.path.join(OPTICAL, name))
            self.assertEqual(header, [count, density], name)
            self.assertEqual(len(rows), count, name)
            self.assertTrue(all(len(r) == 3 for r in rows), name)
            wavelengths = [r[0] for r in rows]
            self.assertEqual(wavelengths, sorted(wavelengths), name)
            by_wavelength = {r[0]: (r[1], r[2]) for r in rows}
            for lam, nk in spots.items():
                self.assertEqual(by_wavelength[lam], nk, "%s at %g um" % (name, lam))

    def test_the_readme_lists_every_table_with_its_checksum(self):
        with open(os.path.join(OPTICAL, "README.md")) as f:
            readme = f.read()
        listed = set(re.findall(r"`([\w.-]+\.lnk)`", readme))
        self.assertEqual(listed, set(os.listdir(OPTICAL)) - {"README.md"})
        for name, (sha, _, _, _) in TABLES.items():
            self.assertRegex(readme, r"`%s` \| `%s`" % (re.escape(name), sha))


if __name__ == "__main__":
    unittest.main()
