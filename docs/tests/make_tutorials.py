"""Writes the tutorial notebooks of docs/tutorials/ (no stored outputs; the documentation
build executes them). Run from the repository root after editing a cell here:

    /usr/bin/python3 docs/tests/make_tutorials.py
"""
import pathlib

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

OUT = pathlib.Path(__file__).resolve().parents[1] / "tutorials"

SETUP = '''import os, pathlib, tempfile, time
t_start = time.perf_counter()
# Run from the repository root, where inputs/ is (this notebook lives in docs/tutorials/).
root = pathlib.Path.cwd().resolve()
while not (root / "inputs").is_dir() and root != root.parent:
    root = root.parent
os.chdir(root)
work = pathlib.Path(tempfile.mkdtemp(prefix="dustflow-tutorial-"))  # the files written here
import numpy as np
import matplotlib.pyplot as plt
import dustflow'''

TIMER = '''print(f"this notebook ran in {time.perf_counter() - t_start:.1f} s")'''


def notebook(name, cells):
    nb = new_notebook(cells=cells, metadata={
        "kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"},
        "language_info": {"name": "python"}})
    nbformat.validate(nb)
    nbformat.write(nb, OUT / name)


def fig1():
    notebook("fig1.ipynb", [
        new_markdown_cell("""# P3 Fig. 1 from Python

The default scenario, `inputs/herbig_ae_rim.toml`: four 2 μm grains on the τ = 0.1 and τ = 1
surfaces of the Herbig Ae rim, run twice as its `[[variants]]` — radial-only radiation pressure
(solid) and the shipped multi-band non-radial field (dashed) — drawn over the τ = 0.1 and τ = 1
surfaces of the same disc, over the configuration's 700 days. This is
`python/examples/fig1.py`."""),
        new_code_cell(SETUP),
        new_code_cell('''config = "inputs/herbig_ae_rim.toml"
ds = dustflow.run(config, threads=2)              # both variants, 700 d, one Dataset
start = np.concatenate([[0], np.cumsum(ds.rowSize.values)])     # the ragged array's offsets
variants = ds["variant"].attrs["flag_meanings"].split()          # "radial_only field"
ds[["label", "variant", "status"]].to_dataframe()'''),
        new_markdown_cell("""`dustflow.environment` evaluates the disc of the same configuration on numpy arrays
(ϱ, z in R\\*): here the radial optical depth τ of P3 eq. 2 for the two contours."""),
        new_code_cell('''env = dustflow.environment(config)
box = env.config["fields"]                                       # the map extent [R*]
rho, z = np.meshgrid(np.linspace(box["rho_min_rstar"], box["rho_max_rstar"], 321),
                     np.linspace(box["z_min_rstar"], box["z_max_rstar"], 129))
fig, ax = plt.subplots(figsize=(7, 4))
ax.contour(rho, z, env.tau(rho, z), levels=[0.1, 1.0], colors="0.6", linewidths=0.8)
labels = list(dict.fromkeys(ds.label.values))                   # one colour per grain
for i, label in enumerate(ds.label.values):
    g = ds.isel(obs=slice(start[i], start[i + 1]))
    variant = variants[int(ds.variant.values[i])]
    ax.plot(g.rho, g.z, "--" if variant == "field" else "-", lw=1.2,
            color=f"C{labels.index(label)}", label=f"{label} ({variant})")
ax.set(xlabel=r"$\\varrho$ [R$_*$]", ylabel="z [R$_*$]", title="P3 Fig. 1, 700 d")
ax.legend(fontsize=6, ncol=2)
plt.show()'''),
        new_code_cell(TIMER),
    ])


def fates():
    notebook("fate_map.ipynb", [
        new_markdown_cell("""# A fate map of a small ensemble

A `[[seeds]]` grid of grains over grain radius × start τ at the Herbig Ae rim, run radial-only
and with the shipped multi-band field, then mapped with the code of `dustflow plot fates`
(`dustflow_plot.fates`). The shipped ensemble `inputs/herbig_ae_fates.toml` (1008 grains,
2000 d) is the full version; this one has 7 radii × 5 start τ at two start radii, for 500 days."""),
        new_code_cell(SETUP),
        new_code_cell('''config = {
    "grain": {"optical_constants": "data/optical/ol-mg50-Dorschner1995.lnk",  # band efficiencies
              "q_star": "mie"},                       # <Q>* of each radius by Mie theory
    "radiation": {"field_file": "inputs/herbig_ae_rim_field_bands.nc"},
    "variants": [{"name": "radial_only", "set": ['radiation.mode="radial"']},
                 {"name": "field", "set": ['radiation.mode="field"']}],
    "integrator": {"t_end_days": 500.0},
    "events": {"sublimation_temperature_k": 1500.0},
    "output": {"cadence_days": 5.0},
    "seeds": [{"kind": "grid", "label": "rim", "rho_rstar": [46.0, 50.0], "n_rho": 2,
               "tau": [0.01, 3.0], "n_tau": 5, "radius_um_log": [0.1, 20.0, 7],
               "velocity": "gas"}],
}
path = dustflow.run(config, output=work / "fates.nc", threads=2)   # writes the file, returns its path
run = dustflow.open(path)
len(run.grains)'''),
        new_markdown_cell("""`fates_table` groups the grains per variant, radius and start τ; `fates_summary` gives one
row per variant for the surface layer (start τ ≤ 1); `fates_figure` draws the maps."""),
        new_code_cell('''import pandas as pd
from dustflow_plot import fates as F
rows = F.fates_table(run)
pd.DataFrame(F.fates_summary(run))'''),
        new_code_cell('''fig = F.fates_figure(run, rows, size=(15, 5.5), dpi=70, title="a small rim ensemble, 500 d")\nplt.show()'''),
        new_code_cell(TIMER),
    ])


def gas():
    notebook("gas_grid.ipynb", [
        new_markdown_cell("""# A gas of your own on an (r, θ) grid

`dustflow.gas_grid` writes numpy arrays given at the nodes r [R\\*] × colatitude θ [rad]
(θ = π/2 is the midplane) as a netCDF series of the MHD-wind environment, and returns the
settings that select it. The gas then acts as the T Tau wind does: Epstein drag, τ integrated
outward from the grid's inner edge. Here: uniform gas in Keplerian rotation, no radiation
pressure, one grain released 1 R\\* above the midplane, which settles."""),
        new_code_cell(SETUP),
        new_code_cell('''r, theta = np.linspace(2, 30, 141), np.linspace(np.pi / 2 - 0.6, np.pi / 2 + 0.6, 61)
R, TH = np.meshgrid(r, theta)
# Keplerian speed [km s-1] around M* = 2 M_sun at cylindrical radius R sin(theta), R* = 2 R_sun
v_k = np.sqrt(2 * 1.32712440018e20 / (R * np.sin(TH) * 2 * 6.957e8)) / 1e3
gas = dustflow.gas_grid(work / "gas.nc", r, theta, density_kg_m3=1e-9, v_r_km_s=0,
                        v_theta_km_s=0, v_phi_km_s=v_k, temperature_k=1000)
gas'''),
        new_code_cell('''ds = dustflow.run({"events": {"r_min_rstar": 2.5, "r_max_rstar": 29},
                   "mhd": {"r_in_thin_rstar": 0.5, "r_in_thick_rstar": 0.6},
                   "radiation": {"mode": "off"}, "integrator": {"t_end_days": 10},
                   "output": {"cadence_days": 0.05},
                   "grains": [{"rho_rstar": 10, "z_rstar": 1}]}, set=gas)
fig, ax = plt.subplots(figsize=(6, 3.5))
ax.plot(ds.time, ds.z)
ax.set(xlabel="t [d]", ylabel="z [R$_*$]", title="settling in uniform Keplerian gas")
plt.show()
print(f"z(0) = {float(ds.z[0]):.3f} R*, z(10 d) = {float(ds.z[-1]):.3f} R*")'''),
        new_code_cell(TIMER),
    ])


def xarray_only():
    notebook("xarray_only.ipynb", [
        new_markdown_cell("""# Reading a run with xarray alone

A trajectory file is CF-1.8 netCDF (a contiguous ragged array, see
[Outputs](../outputs.md)), so xarray reads it without dustflow. The file is made here with
the `dustflow` package, 100 days of the default scenario; `dustflow run
inputs/herbig_ae_rim.toml` writes the same layout."""),
        new_code_cell(SETUP),
        new_code_cell('''path = dustflow.run("inputs/herbig_ae_rim.toml", output=work / "rim.nc",
                    integrator__t_end_days=100)'''),
        new_markdown_cell("""From here on only numpy and xarray: `rowSize` says how many samples of the `obs`
dimension belong to each trajectory, in order."""),
        new_code_cell('''import numpy as np, xarray as xr
ds = xr.open_dataset(path, decode_times=False)  # time as float days
start = np.concatenate([[0], np.cumsum(ds.rowSize.values)])
status = ds.status.attrs["flag_meanings"].split()
for i, label in enumerate(ds.label.values):
    g = ds.isel(obs=slice(start[i], start[i + 1]))
    print(f"{label:12s} rho = {float(g.rho[-1]):6.2f} R*, z = {float(g.z[-1]):5.2f} R*, "
          f"tau = {float(g.tau[-1]):6.2f}, {status[int(ds.status[i])]}")'''),
        new_code_cell('''ds.rho.attrs'''),
        new_code_cell(TIMER),
    ])


def main():
    OUT.mkdir(exist_ok=True)
    fig1()
    fates()
    gas()
    xarray_only()


if __name__ == "__main__":
    main()
