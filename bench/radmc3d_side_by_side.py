#!/usr/bin/env python3
"""Side-by-side benchmark of `dustflow radfield` against RADMC-3D 2.0 on the Herbig Ae rim.

Writes RADMC-3D 2.0 input files for the disc of a dustflow configuration (P3 §2, eqs. 1-2,
docs/model.md §4), runs `radmc3d mctherm` on them, times it (wall, CPU of the child, peak
memory of the child) and compares RADMC-3D's dust temperature with the `temperature` of a
dustflow field file at the midplane τ levels, on the τ surfaces and in the cavity.

RADMC-3D is not part of dustflow: give the path of your own executable (--radmc3d or the
environment variable RADMC3D). Without it the script says so and exits 0.

    python3 bench/radmc3d_side_by_side.py --radmc3d ~/bin/radmc3d --out radmc3d_report.md

File formats: RADMC-3D 2.0 manual, chapter "Main input and output files of RADMC-3D"
(amr_grid.inp, dust_density.inp, dust_temperature.dat, stars.inp, wavelength_micron.inp,
dustopac.inp, dustkappa_*.inp, radmc3d.inp). Units inside: cgs for RADMC-3D's files, lengths
of the disc in R_in, wavelengths in μm.
"""
import argparse
import json
import math
import os
import resource
import shutil
import subprocess
import sys
import tempfile
import time
import tomllib

import numpy as np

R_SUN_CM = 6.957e10        # nominal solar radius [cm] (IAU 2015 B3; dustflow's R_sun)
M_SUN_G = 1.98847e33       # solar mass [g]
H_CGS = 6.62607015e-27     # Planck constant [erg s]
C_CGS = 2.99792458e10      # speed of light [cm s-1]
K_CGS = 1.380649e-16       # Boltzmann constant [erg K-1]
DUST_NAME = "dustflow_grain"  # dustkappa_<name>.inp


# --- Mie efficiencies ---------------------------------------------------------------------
# dustflow's own Mie solver lives in the compiled engine (src/optics/mie.cpp); the Python
# module reaches it only through dustflow.optics, which needs the built extension. This script
# therefore carries its own: the BHMIE algorithm of Bohren & Huffman (1983), "Absorption and
# Scattering of Light by Small Particles", Appendix A (logarithmic derivative D_n by downward
# recurrence, Riccati-Bessel ψ_n, χ_n by upward recurrence, a_n and b_n of their eq. 4.88).

def _log_derivative(y, n_max):
    """D_n(y) = ψ_n'(y)/ψ_n(y) for n = 0 … n_max by downward recurrence (B&H eq. 4.89)."""
    n_start = int(max(n_max, abs(y)) + 15)
    d = np.zeros(n_start + 1, dtype=complex)
    for n in range(n_start, 0, -1):
        d[n - 1] = n / y - 1.0 / (d[n] + n / y)
    return d[: n_max + 1]


def bhmie(x, m):
    """Q_ext, Q_sca, g of a homogeneous sphere of size parameter x = 2πa/λ and relative
    refractive index m = n + ik (k ≥ 0), by BHMIE (Bohren & Huffman 1983, Appendix A)."""
    n_stop = int(x + 4.0 * x ** (1.0 / 3.0) + 2.0)
    d = _log_derivative(m * x, n_stop)
    psi0, psi1 = math.cos(x), math.sin(x)
    chi0, chi1 = -math.sin(x), math.cos(x)
    xi1 = complex(psi1, -chi1)
    q_ext = q_sca = g_sum = 0.0
    a_prev = b_prev = 0.0j
    for n in range(1, n_stop + 1):
        psi = (2 * n - 1) * psi1 / x - psi0
        chi = (2 * n - 1) * chi1 / x - chi0
        xi = complex(psi, -chi)
        da, db = d[n] / m + n / x, m * d[n] + n / x
        a = (da * psi - psi1) / (da * xi - xi1)
        b = (db * psi - psi1) / (db * xi - xi1)
        q_ext += (2 * n + 1) * (a.real + b.real)
        q_sca += (2 * n + 1) * (abs(a) ** 2 + abs(b) ** 2)
        g_sum += (2 * n + 1) / (n * (n + 1)) * (a * b.conjugate()).real
        if n > 1:  # B&H eq. 4.92, the (n-1, n) pair
            g_sum += (n - 1) * (n + 1) / n * (a_prev * a.conjugate() + b_prev * b.conjugate()).real
        a_prev, b_prev = a, b
        psi0, psi1, chi0, chi1, xi1 = psi1, psi, chi1, chi, complex(psi, -chi)
    q_ext *= 2.0 / x ** 2
    q_sca *= 2.0 / x ** 2
    g = 4.0 * g_sum / (x ** 2 * q_sca) if q_sca > 0 else 0.0
    return q_ext, q_sca, g


# --- optical constants and the opacity table ------------------------------------------------

def read_lnk(path):
    """λ [μm], n, k of a .lnk table (first non-comment line: N_λ and a density, unused)."""
    rows = [ln.split() for ln in open(path) if ln.strip() and not ln.lstrip().startswith("#")]
    data = np.array([[float(v) for v in r[:3]] for r in rows[1:]])
    return data[:, 0], data[:, 1], data[:, 2]


def refractive_index(lnk, wavelength_um):
    """n + ik at λ [μm]: linear in ln λ between rows, held at the end values outside the table
    (as dustflow's refractiveIndexAt, src/optics/optical_constants.cpp)."""
    lam, n, k = lnk
    ln_lam = np.log(np.clip(wavelength_um, lam[0], lam[-1]))
    return np.interp(ln_lam, np.log(lam), n) + 1j * np.interp(ln_lam, np.log(lam), k)


def opacity_table(lnk, wavelength_um, radius_um, density_g_cm3):
    """κ_abs, κ_sca [cm² g⁻¹] and g per wavelength [μm] of one sphere of radius [μm]."""
    m = refractive_index(lnk, wavelength_um)
    q = np.array([bhmie(2.0 * math.pi * radius_um / lam, mi) for lam, mi in zip(wavelength_um, m)])
    area_per_mass_cm2_g = 3.0 / (4.0 * radius_um * 1e-4 * density_g_cm3)  # πa² / (4/3 πa³ ρ)
    q_abs = q[:, 0] - q[:, 1]
    return {"wavelength_um": np.asarray(wavelength_um), "q_ext": q[:, 0], "q_sca": q[:, 1],
            "g": q[:, 2], "kappa_abs_cm2_g": q_abs * area_per_mass_cm2_g,
            "kappa_sca_cm2_g": q[:, 1] * area_per_mass_cm2_g}


def planck_lambda(wavelength_um, t_k):
    """B_λ(T) up to a constant factor (shape only)."""
    lam_cm = np.asarray(wavelength_um) * 1e-4
    return lam_cm ** -5 / np.expm1(H_CGS * C_CGS / (lam_cm * K_CGS * t_k))


def stellar_mean(wavelength_um, values, t_star_k):
    """⟨values⟩* weighted by the star's B_λ (P3 eq. 5), trapezoid in ln λ (as dustflow)."""
    w = planck_lambda(wavelength_um, t_star_k) * np.asarray(wavelength_um)
    ln_lam = np.log(wavelength_um)
    return np.trapz(w * values, ln_lam) / np.trapz(w, ln_lam)


# --- the disc: P3 eqs. 1-2 and the rim step ---------------------------------------------------

def disc_parameters(config):
    """The [disc] numbers HerbigAeDisc reads, with dustflow's defaults (config.h)."""
    d = config["disc"]
    return {"r_in_rstar": d["r_in_rstar"], "p": d.get("p", 2.0), "m": d.get("m", 1.25),
            "h0": d.get("h0", 1800.0), "tau_coefficient": d.get("tau_coefficient", 790.0),
            "rim_width_rin": d.get("rim_width_rin", 0.005)}


def dust_density_d(disc, rho_rin, z_rin):
    """D(ϱ, z) of P3 eq. 1 times the logistic rim step (docs/model.md §4); ϱ, z in R_in."""
    d = rho_rin ** -disc["p"] * np.exp(-disc["h0"] * z_rin ** 2 * rho_rin ** (-2.0 * disc["m"]))
    return d / (1.0 + np.exp(-(rho_rin - 1.0) / disc["rim_width_rin"]))


def rho_dust_g_cm3(disc, r_in_cm, kappa_ext_star_cm2_g, r_rin, theta_rad):
    """ρ_dust [g cm⁻³] at spherical (r [R_in], θ): dτ/dl = C D / R_in (P3 eq. 2) = ρ κ_ext*."""
    d = dust_density_d(disc, r_rin * np.sin(theta_rad), r_rin * np.cos(theta_rad))
    return disc["tau_coefficient"] * d / (r_in_cm * kappa_ext_star_cm2_g)


# --- the grid ---------------------------------------------------------------------------------

def r_walls_rin(r_min=0.45, r_max=3.0, fine_lo=0.95, fine_hi=1.05, dr_fine=2.5e-4, growth=1.04):
    """r cell walls [R_in]: uniform dr_fine over the rim (fine_lo … fine_hi, resolving the rim
    step of width 0.005 R_in and the first τ ≈ 10 of the midplane), growing by `growth` per
    cell outward and inward from it, as dustflow's radfield grids (dr_min, r_growth)."""
    fine = np.linspace(fine_lo, fine_hi, int(round((fine_hi - fine_lo) / dr_fine)) + 1)
    return np.concatenate([_grown(fine_lo, r_min, dr_fine, growth)[::-1], fine[1:-1],
                           _grown(fine_hi, r_max, dr_fine, growth)])


def _grown(start, end, step, growth):
    """Walls from start to end (either side) with steps step·growth^i, the last one at end."""
    walls, x, sign = [start], start, 1.0 if end > start else -1.0
    while sign * (end - x) > step * 1.5:
        step *= growth
        x += sign * step
        walls.append(x)
    walls[-1] = end
    return np.array(walls)


def theta_walls_rad(fine_deg=8.0, dfine_deg=0.1, max_deg=35.0, growth=1.15):
    """θ cell walls [rad], both hemispheres (RADMC-3D's anisotropic scattering allows no
    midplane mirror): elevation steps dfine_deg up to fine_deg, then growing to max_deg, as
    dustflow's radfield elevation grid (delevation, elevation_fine_max, elevation_max)."""
    elev = list(np.arange(0.0, fine_deg + 0.5 * dfine_deg, dfine_deg))
    step = dfine_deg
    while elev[-1] < max_deg - 1.5 * step:
        step *= growth
        elev.append(elev[-1] + step)
    elev[-1] = max_deg
    elev = np.array(elev)
    return np.radians(90.0 + np.concatenate([-elev[::-1], elev[1:]]))


# --- RADMC-3D 2.0 input files -------------------------------------------------------------------

def write_lines(path, lines):
    with open(path, "w") as f:
        f.write("\n".join(str(v) for v in lines) + "\n")


def write_amr_grid(workdir, r_walls_cm, theta_walls):
    """amr_grid.inp: iformat 1, grid style 0 (regular), coordsystem 100 (spherical),
    gridinfo 0, r and θ active, one φ cell (axisymmetric); walls r [cm], θ and φ [rad]."""
    head = [1, 0, 100, 0, "1 1 0", f"{len(r_walls_cm) - 1} {len(theta_walls) - 1} 1"]
    walls = [f"{v:.15e}" for v in (*r_walls_cm, *theta_walls, 0.0, 2.0 * math.pi)]
    write_lines(os.path.join(workdir, "amr_grid.inp"), head + walls)


def write_cell_field(path, values_r_theta):
    """dust_density.inp layout (iformat 1, nrcells, nrspec 1, then r fastest, θ next)."""
    flat = np.asarray(values_r_theta).ravel(order="F")
    write_lines(path, [1, flat.size, 1] + [f"{v:.9e}" for v in flat])


def write_wavelengths(workdir, wavelength_um):
    write_lines(os.path.join(workdir, "wavelength_micron.inp"),
                [len(wavelength_um)] + [f"{v:.9e}" for v in wavelength_um])


def write_stars(workdir, star, wavelength_um):
    """stars.inp iformat 2: one star at the origin, radius [cm], mass [g], a blackbody of
    T* (a negative first flux value is −T* [K], the manual's blackbody shorthand)."""
    r_cm, m_g = star["radius_rsun"] * R_SUN_CM, star["mass_msun"] * M_SUN_G
    lines = [2, f"1 {len(wavelength_um)}", f"{r_cm:.9e} {m_g:.9e} 0.0 0.0 0.0"]
    lines += [f"{v:.9e}" for v in wavelength_um] + [f"{-star['temperature_k']:.6e}"]
    write_lines(os.path.join(workdir, "stars.inp"), lines)


def write_opacities(workdir, table, lnk_name, radius_um):
    """dustkappa_<name>.inp (iformat 3: λ [μm], κ_abs, κ_sca [cm² g⁻¹], g) and dustopac.inp
    (iformat 2, one species, input style 1, thermal grain)."""
    rows = [f"{l:.9e} {a:.9e} {s:.9e} {g:.6f}" for l, a, s, g in zip(
        table["wavelength_um"], table["kappa_abs_cm2_g"], table["kappa_sca_cm2_g"], table["g"])]
    head = [f"# {radius_um:g} um spheres of {lnk_name}: Mie (BHMIE, Bohren & Huffman 1983)",
            3, len(rows)]
    write_lines(os.path.join(workdir, f"dustkappa_{DUST_NAME}.inp"), head + rows)
    write_lines(os.path.join(workdir, "dustopac.inp"),
                [2, 1, "-" * 40, 1, 0, DUST_NAME, "-" * 40])


def write_control(workdir, photons, threads):
    """radmc3d.inp. scattering_mode_max = 2 keeps the Henyey-Greenstein g of the opacity file
    (the manual: 1 would force isotropic scattering), as dustflow's band field
    (scattering = henyey_greenstein). setthreads: assumed read from radmc3d.inp by an OpenMP
    build of RADMC-3D 2.0 (it is also a command-line option, passed as well)."""
    write_lines(os.path.join(workdir, "radmc3d.inp"),
                [f"nphot = {photons}", "scattering_mode_max = 2", "istar_sphere = 0",
                 f"setthreads = {threads}"])


def write_inputs(args, config):
    """Every RADMC-3D input file in args.workdir; returns the grid and the opacity summary."""
    disc, star = disc_parameters(config), config["star"]
    r_in_cm = disc["r_in_rstar"] * star["radius_rsun"] * R_SUN_CM
    wavelength_um = np.logspace(-1.0, 3.0, 100)  # 0.1-1000 μm, 100 points
    lnk = read_lnk(args.lnk)
    grain_density_g_cm3 = config.get("grain", {}).get("density_kg_m3", 3000.0) * 1e-3
    table = opacity_table(lnk, wavelength_um, args.radius_um, grain_density_g_cm3)
    kappa_ext = table["kappa_abs_cm2_g"] + table["kappa_sca_cm2_g"]
    kappa_ext_star_cm2_g = stellar_mean(wavelength_um, kappa_ext, star["temperature_k"])
    r_w, th_w = r_walls_rin(), theta_walls_rad()
    r_c, th_c = 0.5 * (r_w[1:] + r_w[:-1]), 0.5 * (th_w[1:] + th_w[:-1])
    rr, tt = np.meshgrid(r_c, th_c, indexing="ij")
    rho = rho_dust_g_cm3(disc, r_in_cm, kappa_ext_star_cm2_g, rr, tt)
    write_amr_grid(args.workdir, r_w * r_in_cm, th_w)
    write_cell_field(os.path.join(args.workdir, "dust_density.inp"), rho)
    write_wavelengths(args.workdir, wavelength_um)
    write_stars(args.workdir, star, wavelength_um)
    write_opacities(args.workdir, table, os.path.basename(args.lnk), args.radius_um)
    write_control(args.workdir, args.photons, args.threads)
    q_ext_star = stellar_mean(wavelength_um, table["q_ext"], star["temperature_k"])
    return {"r_centres_rin": r_c, "theta_centres_rad": th_c, "r_in_cm": r_in_cm,
            "kappa_ext_star_cm2_g": kappa_ext_star_cm2_g, "q_ext_star": q_ext_star,
            "cells": [len(r_c), len(th_c), 1]}


# --- running RADMC-3D ---------------------------------------------------------------------------

def run_radmc3d(executable, workdir, threads):
    """`radmc3d mctherm setthreads N` in workdir: wall [s], CPU [s] and peak RSS [MB] of the
    child (resource.getrusage(RUSAGE_CHILDREN); ru_maxrss is in kB on Linux)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    proc = subprocess.run([executable, "mctherm", "setthreads", str(threads)], cwd=workdir,
                          capture_output=True, text=True)
    wall_s = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        raise RuntimeError(f"radmc3d mctherm failed (exit {proc.returncode}):\n{proc.stdout[-2000:]}"
                           f"{proc.stderr[-2000:]}")
    cpu_s = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"wall_s": wall_s, "cpu_s": cpu_s, "peak_memory_mb": after.ru_maxrss / 1024.0}


def read_cell_field(path, n_r, n_theta):
    """A dust_temperature.dat (same layout as dust_density.inp): the first species, (r, θ)."""
    values = np.array(open(path).read().split(), dtype=float)
    iformat, n_cells, n_spec = (int(v) for v in values[:3])
    if iformat != 1 or n_cells != n_r * n_theta or n_spec < 1:
        raise ValueError(f"{path}: header {iformat} {n_cells} {n_spec}, expected 1 {n_r * n_theta} ≥1")
    return values[3: 3 + n_cells].reshape((n_r, n_theta), order="F")


# --- the dustflow field and the comparison points --------------------------------------------

def read_field(path):
    """r [R_in], θ [rad], τ and T [K] on (r, θ) of a dustflow field (docs/radiation_field.md
    "File contract"; the variables are (r, theta), r in R_in with its metres in `units`)."""
    import netCDF4
    with netCDF4.Dataset(path) as ds:
        field = {"r_rin": np.asarray(ds["r"][:], float), "theta_rad": np.asarray(ds["theta"][:], float),
                 "tau": _r_theta(ds, "tau"), "temperature_k": _r_theta(ds, "temperature"),
                 "summary": getattr(ds, "radfield_summary", "")}
    return field


def _r_theta(ds, name):
    var = ds[name]
    data = np.asarray(var[:], float)
    return data.T if var.dimensions == ("theta", "r") else data


def interpolate(x_nodes, y_nodes, values, x, y):
    """Bilinear interpolation of values(x, y) on a rectilinear grid, clamped at its edges."""
    i = np.clip(np.searchsorted(x_nodes, x) - 1, 0, len(x_nodes) - 2)
    j = np.clip(np.searchsorted(y_nodes, y) - 1, 0, len(y_nodes) - 2)
    u = np.clip((x - x_nodes[i]) / (x_nodes[i + 1] - x_nodes[i]), 0.0, 1.0)
    v = np.clip((y - y_nodes[j]) / (y_nodes[j + 1] - y_nodes[j]), 0.0, 1.0)
    return ((1 - u) * (1 - v) * values[i, j] + u * (1 - v) * values[i + 1, j]
            + (1 - u) * v * values[i, j + 1] + u * v * values[i + 1, j + 1])


def _crossing(xs, taus, level):
    """First x where the monotone-rising part of taus reaches level (linear), or None."""
    above = np.nonzero(taus >= level)[0]
    if len(above) == 0 or above[0] == 0:
        return None
    k = above[0]
    return xs[k - 1] + (level - taus[k - 1]) * (xs[k] - xs[k - 1]) / (taus[k] - taus[k - 1])


def comparison_points(field, tau_levels, surface_r_rin=(1.05, 1.2, 1.5, 2.0),
                      cavity_r_rin=(0.5, 0.7, 0.9)):
    """(label, r [R_in], θ [rad]) points: the midplane where the field's τ reaches each level,
    the τ-level surfaces at several r (θ from the pole side), and the cavity's midplane."""
    r, th, tau = field["r_rin"], field["theta_rad"], field["tau"]
    j_mid = int(np.argmin(abs(th - 0.5 * math.pi)))
    points = []
    for level in tau_levels:
        r_hit = _crossing(r, tau[:, j_mid], level)
        if r_hit is not None:
            points.append((f"midplane tau = {level:g}", r_hit, th[j_mid]))
    for level in tau_levels:
        for r0 in surface_r_rin:
            tau_theta = np.array([interpolate(r, th, tau, r0, t) for t in th])
            th_hit = _crossing(th, tau_theta, level)
            if th_hit is not None:
                points.append((f"tau = {level:g} surface, r = {r0:g} R_in", r0, th_hit))
    points += [(f"cavity, r = {r0:g} R_in", r0, th[j_mid]) for r0 in cavity_r_rin]
    return points


def compare(field, grid, t_radmc_k, tau_levels):
    """Rows of T_dustflow, T_RADMC-3D [K] and their difference at the comparison points."""
    rows = []
    for label, r0, th0 in comparison_points(field, tau_levels):
        t_df = float(interpolate(field["r_rin"], field["theta_rad"], field["temperature_k"], r0, th0))
        t_rm = float(interpolate(grid["r_centres_rin"], grid["theta_centres_rad"], t_radmc_k, r0, th0))
        rows.append({"point": label, "r_rin": r0, "theta_deg": math.degrees(th0),
                     "t_dustflow_k": t_df, "t_radmc3d_k": t_rm, "dt_k": t_rm - t_df,
                     "dt_relative": (t_rm - t_df) / t_df})
    return rows


def dustflow_timing(summary):
    """The "time:" line of the field's radfield_summary, or None."""
    for line in summary.splitlines():
        if line.startswith("time:"):
            return line[len("time:"):].strip()
    return None


# --- the report -----------------------------------------------------------------------------------

def write_report(path, report):
    if path.endswith(".json"):
        with open(path, "w") as f:
            json.dump(report, f, indent=2)
        return
    r, df = report["radmc3d"], report["dustflow"]
    lines = ["# dustflow radfield against RADMC-3D 2.0", "",
             f"Disc: `{report['config']}`; field: `{report['field']}`; grain: {report['grain']}.",
             f"RADMC-3D grid {report['cells'][0]} × {report['cells'][1]} × 1 cells, "
             f"{report['photons']} photons, {report['threads']} threads; "
             f"⟨Q_ext⟩* of the written opacities {report['q_ext_star']:.5f} "
             f"(config q_star {report['q_star_config']}).", "",
             "| code | wall [s] | CPU [s] | peak memory [MB] |", "|---|---:|---:|---:|",
             f"| RADMC-3D `mctherm` | {r['wall_s']:.1f} | {r['cpu_s']:.1f} | {r['peak_memory_mb']:.1f} |",
             f"| dustflow radfield | {df['timing']} | time it yourself | (e.g. `/usr/bin/time -v`) |",
             "", "| point | r [R_in] | θ [deg] | T dustflow [K] | T RADMC-3D [K] | ΔT [K] | ΔT/T |",
             "|---|---:|---:|---:|---:|---:|---:|"]
    lines += [f"| {c['point']} | {c['r_rin']:.4f} | {c['theta_deg']:.3f} | {c['t_dustflow_k']:.1f} | "
              f"{c['t_radmc3d_k']:.1f} | {c['dt_k']:+.1f} | {100 * c['dt_relative']:+.2f} % |"
              for c in report["comparison"]]
    lines += ["", "```json", json.dumps(report, indent=2), "```"]
    write_lines(path, lines)


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--radmc3d", default=os.environ.get("RADMC3D"),
                   help="path of the radmc3d executable (default: $RADMC3D)")
    p.add_argument("--config", default="inputs/herbig_ae_rim.toml")
    p.add_argument("--field", default="inputs/herbig_ae_rim_field_bands.nc")
    p.add_argument("--lnk", default="data/optical/ol-mg50-Dorschner1995.lnk")
    p.add_argument("--radius-um", type=float, default=2.0, help="grain radius [um]")
    p.add_argument("--photons", type=int, default=5_000_000)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--workdir", help="scratch folder (default: a temporary one, removed)")
    p.add_argument("--out", default="radmc3d_side_by_side.md", help="report (.md or .json)")
    p.add_argument("--write-only", action="store_true",
                   help="write the RADMC-3D input files into --workdir and stop")
    return p.parse_args(argv)


def side_by_side(args, config):
    grid = write_inputs(args, config)
    if args.write_only:
        print(f"RADMC-3D input files written to {args.workdir}")
        return
    timing = run_radmc3d(args.radmc3d, args.workdir, args.threads)
    t_radmc_k = read_cell_field(os.path.join(args.workdir, "dust_temperature.dat"),
                                len(grid["r_centres_rin"]), len(grid["theta_centres_rad"]))
    field = read_field(args.field)
    levels = config.get("events", {}).get("tau_levels", [0.1, 1.0])
    report = {"config": args.config, "field": args.field, "photons": args.photons,
              "threads": args.threads, "cells": grid["cells"],
              "grain": f"{args.radius_um:g} um, {os.path.basename(args.lnk)}",
              "q_ext_star": grid["q_ext_star"], "q_star_config": config.get("grain", {}).get("q_star"),
              "kappa_ext_star_cm2_g": grid["kappa_ext_star_cm2_g"], "radmc3d": timing,
              "dustflow": {"timing": dustflow_timing(field["summary"]) or "not in the field file"},
              "comparison": compare(field, grid, t_radmc_k, levels)}
    write_report(args.out, report)
    worst = max(abs(c["dt_relative"]) for c in report["comparison"])
    print(f"report written to {args.out}: largest |ΔT/T| = {100 * worst:.2f} %")


def main(argv=None):
    args = parse_args(argv)
    if not args.radmc3d and not args.write_only:
        print("radmc3d not given: skipped")
        return 0
    if args.write_only and not args.workdir:
        print("--write-only needs --workdir", file=sys.stderr)
        return 2
    if args.radmc3d and not args.write_only:
        found = shutil.which(args.radmc3d)
        if not found:
            print(f"radmc3d not found or not executable: {args.radmc3d}", file=sys.stderr)
            return 2
        args.radmc3d = os.path.abspath(found)  # it runs in the workdir
    with open(args.config, "rb") as f:
        config = tomllib.load(f)
    temporary = args.workdir is None
    if temporary:
        args.workdir = tempfile.mkdtemp(prefix="radmc3d_side_by_side_")
    os.makedirs(args.workdir, exist_ok=True)
    try:
        side_by_side(args, config)
    finally:
        if temporary:
            shutil.rmtree(args.workdir, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
