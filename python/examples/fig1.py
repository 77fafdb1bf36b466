"""P3 Fig. 1 from Python: the four Herbig Ae rim grains of inputs/herbig_ae_rim.toml, radial-only
radiation pressure (solid) and the non-radial field (dashed), over the tau = 0.1 and 1 surfaces.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/fig1.py [OUT.png [T_END_DAYS]]
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import dustflow

CONFIG = os.path.join(os.path.dirname(os.path.abspath(__file__)), "../../inputs/herbig_ae_rim.toml")
png = sys.argv[1] if len(sys.argv) > 1 else "herbig_ae_rim_fig1.png"
t_end_days = float(sys.argv[2]) if len(sys.argv) > 2 else 700.0  # the configuration's 700 d

ds = dustflow.run(CONFIG, integrator__t_end_days=t_end_days)  # both [[variants]], one Dataset
start = np.concatenate([[0], np.cumsum(ds.rowSize.values)])
variants = ds["variant"].attrs["flag_meanings"].split()  # "radial_only field"
env = dustflow.environment(CONFIG)  # tau(rho, z) of the same disc [R*]
box = env.config["fields"]  # the configuration's map extent [R*]
rho, z = np.meshgrid(np.linspace(box["rho_min_rstar"], box["rho_max_rstar"], 321),
                     np.linspace(box["z_min_rstar"], box["z_max_rstar"], 129))
fig, ax = plt.subplots(figsize=(7, 4))
ax.contour(rho, z, env.tau(rho, z), levels=[0.1, 1.0], colors="0.6", linewidths=0.8)
labels = list(dict.fromkeys(ds.label.values))  # one colour per grain, both variants
for i, label in enumerate(ds.label.values):
    g = ds.isel(obs=slice(start[i], start[i + 1]))
    field = variants[int(ds.variant.values[i])] == "field"
    ax.plot(g.rho, g.z, "--" if field else "-", color=f"C{labels.index(label)}", lw=1.2,
            label=f"{label} ({variants[int(ds.variant.values[i])]})")
ax.set(xlabel=r"$\varrho$ [R$_*$]", ylabel="z [R$_*$]", title=f"P3 Fig. 1, {t_end_days:g} d")
ax.legend(fontsize=6, ncol=2)
fig.savefig(png, dpi=120)
print(png)
