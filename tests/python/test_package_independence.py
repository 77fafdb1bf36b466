"""The Python core stands on its own: `dustflow` needs numpy, pandas, xarray and netCDF4, never
matplotlib or the plotting package, which depends on it; a copy without the compiled engine
still reads output files, and its engine commands say what is missing."""
import os
import subprocess
import sys
import textwrap

import dustflow

PACKAGE_PATH = os.path.dirname(os.path.dirname(os.path.abspath(dustflow.__file__)))
SOURCE_PYTHON = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__)))), "python")

BLOCK = textwrap.dedent("""
    import sys
    class Block:
        def find_spec(self, name, path=None, target=None):
            if name.split(".")[0] in ("matplotlib", "dustflow_plot"):
                raise ImportError(name + " is blocked")
    sys.meta_path.insert(0, Block())
""")


def _python(code, path, cwd):
    return subprocess.run([sys.executable, "-c", BLOCK + textwrap.dedent(code)], cwd=cwd,
                          env=dict(os.environ, PYTHONPATH=path), capture_output=True, text=True,
                          timeout=120)


def test_dustflow_imports_and_runs_without_matplotlib_or_the_plotting_package(tmp_path):
    config = tmp_path / "g.toml"
    config.write_text("[integrator]\nt_end_days = 2.0\n[[grains]]\nrho_rstar = 46.0\n"
                      "tau = 0.1\n")
    r = _python(f"""
        import dustflow
        ds = dustflow.run({str(config)!r})
        assert ds.sizes["trajectory"] == 1
        assert not any(m.split(".")[0] in ("matplotlib", "dustflow_plot") for m in sys.modules)
        print("ok")
    """, PACKAGE_PATH, tmp_path)
    assert r.returncode == 0, r.stderr
    assert "ok" in r.stdout


def test_a_copy_without_the_engine_reads_files_and_names_what_is_missing(tmp_path):
    out = tmp_path / "g.nc"
    config = tmp_path / "g.toml"
    config.write_text("[integrator]\nt_end_days = 2.0\n[[grains]]\nrho_rstar = 46.0\n"
                      "tau = 0.1\n")
    dustflow.run(str(config), output=str(out))
    r = _python(f"""
        import dustflow
        assert "not built" in dustflow.__version__
        run = dustflow.open({str(out)!r})
        print("grains", len(run.events) >= 0)
        try:
            dustflow.run({str(config)!r})
        except ImportError as e:
            print("engine:", e)
    """, SOURCE_PYTHON, tmp_path)
    assert r.returncode == 0, r.stderr
    assert "engine: dustflow.run needs the compiled engine dustflow._native" in r.stdout
