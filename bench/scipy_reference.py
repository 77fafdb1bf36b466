#!/usr/bin/python3
"""Reference Python implementation with scipy.integrate.solve_ivp (LSODA, Radau): the script
the paper's authors and most users write, here written with care (scalar `math`, an analytic
Jacobian) so that it is a fair contender.

Same equations as dustflow: P3 eqs. 6-8 (docs/model.md §2) with Epstein drag μ = K T^½ D (P3
eq. 9), the [R] temperature law, radial-only radiation pressure β = B e^-τ r̂ (P3 eqs. 3-4) and
point-mass gravity; and the SAME τ: dustflow's own τ grid (dumped by `dustflow_bench dump`,
nodes in (r, s = |z|/ϱ)) interpolated with the same C¹ Catmull-Rom bicubic (mirror-even in s),
so the right-hand side agrees with dustflow's to rounding. K, B and the start states are taken
from the dump (dustflow's prepareGrains), so the start is identical too.

Problem D (the T Tau MHD wind, P3 eqs. 10-15): the same node fields as dustflow's
MhdWindEnvironment (dumped to PREFIX.mhd.bin: ρ_gas, v_ϱ, v_φ, v_z, τ per snapshot on the (r, θ)
cell centres), bilinear in (r, θ) with clamping, linear in time between snapshots (P3 eqs.
11-12); T from the [R] law with that τ; μ = K T^½ ρ_gas (docs/model.md §6); β = B e^-τ r̂ (P3
eq. 10, radial). No analytic Jacobian there (solve_ivp's finite differences, as most scripts
do), and the integration runs straight across the snapshot times.

Usage: scipy_reference.py PREFIX --method LSODA|Radau --rtol R --atol A [--repeats N]
       [--first K | --only I] --out OUT.json
       (PREFIX.json + PREFIX.tau.bin or PREFIX.mhd.bin from dustflow_bench dump)
"""
import argparse
import bisect
import json
import math
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp


class TauGrid:
    """UniformCubicGrid2D (src/numerics/cubic_grid.cpp) in Python."""

    def __init__(self, g, data):
        self.x0, self.nx, self.y0, self.ny = g["x0"], g["nx"], g["y0"], g["ny"]
        self.dx = (g["x1"] - g["x0"]) / (self.nx - 1)
        self.dy = (g["y1"] - g["y0"]) / (self.ny - 1)
        self.rows = data.reshape(self.nx, self.ny).tolist()  # list access is fast for scalars

    def at(self, ix, iy):
        if iy < 0:
            return self.at(ix, -iy)  # even in y (midplane symmetry)
        if iy >= self.ny:
            return 2 * self.at(ix, self.ny - 1) - self.at(ix, self.ny - 2)
        if ix < 0:
            return 2 * self.at(0, iy) - self.at(1, iy)
        if ix >= self.nx:
            return 2 * self.at(self.nx - 1, iy) - self.at(self.nx - 2, iy)
        return self.rows[ix][iy]

    @staticmethod
    def weights(t):
        t2 = t * t
        t3 = t2 * t
        return ((0.5 * (-t3 + 2 * t2 - t), 0.5 * (3 * t3 - 5 * t2 + 2),
                 0.5 * (-3 * t3 + 4 * t2 + t), 0.5 * (t3 - t2)),
                (0.5 * (-3 * t2 + 4 * t - 1), 0.5 * (9 * t2 - 10 * t),
                 0.5 * (-9 * t2 + 8 * t + 1), 0.5 * (3 * t2 - 2 * t)))

    def evaluate(self, x, y):
        fx = (x - self.x0) / self.dx
        fy = (y - self.y0) / self.dy
        ix = min(max(int(math.floor(fx)), 0), self.nx - 2)
        iy = min(max(int(math.floor(fy)), 0), self.ny - 2)
        wx, dwx = self.weights(fx - ix)
        wy, dwy = self.weights(fy - iy)
        interior = 1 <= ix <= self.nx - 3 and 1 <= iy <= self.ny - 3
        v = gx = gy = 0.0
        for a in range(4):
            if interior:
                row = self.rows[ix - 1 + a]
                f = row[iy - 1:iy + 3]
            else:
                f = [self.at(ix - 1 + a, iy - 1 + b) for b in range(4)]
            r = wy[0] * f[0] + wy[1] * f[1] + wy[2] * f[2] + wy[3] * f[3]
            dr = dwy[0] * f[0] + dwy[1] * f[1] + dwy[2] * f[2] + dwy[3] * f[3]
            v += wx[a] * r
            gx += dwx[a] * r
            gy += wx[a] * dr
        return v, gx / self.dx, gy / self.dy


class Grain:
    """One grain: the local forces (GrainForces::evaluate), the RHS and the Jacobian."""

    def __init__(self, prob, grid, K, B):
        self.p = prob
        self.grid = grid
        self.K, self.B = K, B
        self.radial = prob["radiation"] == "radial"
        self.nrhs = self.njac = 0

    def forces(self, rho, z):
        p = self.p
        rin = p["r_in"]
        r2 = rho * rho + z * z
        r = math.sqrt(r2)
        x = rho / rin
        xm = x ** (-2.0 * p["m"])
        zeta = z / rin
        d = x ** (-p["p"]) * math.exp(-p["h0"] * zeta * zeta * xm)
        dlnd = (-p["p"] / rho + 2.0 * p["m"] * p["h0"] * zeta * zeta * xm / rho,
                -2.0 * p["h0"] * z / (rin * rin) * xm)
        sgn = -1.0 if z < 0.0 else 1.0
        val, gr, gs = self.grid.evaluate(r, abs(z) / rho)
        tau = max(0.0, val)
        gs *= sgn
        dtau = (gr * rho / r - gs * z / (rho * rho), gr * z / r + gs / rho)
        if val < 0.0:
            dtau = (0.0, 0.0)
        dd = p["psi_thick"] - p["psi_thin"]
        et = math.exp(-tau)
        psi = p["psi_thin"] + dd * (1.0 - et)
        temp = p["t_star_k"] * math.sqrt(0.5 / r) * psi ** 0.25
        dlt_tau = 0.25 * dd * et / psi
        dlnt = (-0.5 * rho / r2 + dlt_tau * dtau[0], -0.5 * z / r2 + dlt_tau * dtau[1])
        cap = p["temperature_cap_k"]
        if cap and cap > 0.0 and temp > cap:
            temp, dlnt = cap, (0.0, 0.0)
        sq = math.sqrt(temp)
        mu = self.K * sq * d
        dmu = tuple(self.K * (sq * d * dlnd[j] + 0.5 * d * temp * dlnt[j] / sq) for j in range(2))
        r3 = r2 * r
        grav = (-rho / r3, -z / r3)
        # ∂(-x_i/r^3)/∂x_j = -δ_ij/r^3 + 3 x_i x_j / r^5
        xs = (rho, z)
        dgrav = [[(-1.0 if i == j else 0.0) / r3 + 3.0 * xs[i] * xs[j] / (r3 * r2)
                  for j in range(2)] for i in range(2)]
        rad = (0.0, 0.0)
        drad = [[0.0, 0.0], [0.0, 0.0]]
        if self.radial:
            att = self.B * et
            rad = (att * rho / r3, att * z / r3)
            drad = [[att * ((1.0 if i == j else 0.0) / r3 - 3.0 * xs[i] * xs[j] / (r3 * r2))
                     - rad[i] * dtau[j] for j in range(2)] for i in range(2)]
        return mu, dmu, grav, dgrav, rad, drad

    def rhs(self, t, y):
        self.nrhs += 1
        rho, phi, z, vr, om, vz = y
        mu, _, g, _, a, _ = self.forces(rho, z)
        uphi = 1.0 / math.sqrt(rho)  # Keplerian gas (0, ϱ^-½, 0)
        return [vr, om, vz,
                rho * om * om + g[0] - mu * vr + a[0],
                -2.0 * vr * om / rho - mu * (om - uphi / rho),
                g[1] - mu * vz + a[1]]

    def jac(self, t, y):
        self.njac += 1
        rho, phi, z, vr, om, vz = y
        mu, dmu, g, dg, a, da = self.forces(rho, z)
        uphi = 1.0 / math.sqrt(rho)
        duphi = -0.5 / (rho * math.sqrt(rho))
        J = np.zeros((6, 6))
        J[0, 3] = J[1, 4] = J[2, 5] = 1.0
        pos = (0, 2)
        for j in range(2):
            cen = om * om if j == 0 else 0.0
            J[3, pos[j]] = cen + dg[0][j] - dmu[j] * vr + da[0][j]
            J[5, pos[j]] = dg[1][j] - dmu[j] * vz + da[1][j]
        J[3, 3] = -mu
        J[3, 4] = 2.0 * rho * om
        J[5, 5] = -mu
        J[4, 0] = (2.0 * vr * om / (rho * rho) - dmu[0] * (om - uphi / rho)
                   + mu * (duphi / rho - uphi / (rho * rho)))
        J[4, 2] = -dmu[1] * (om - uphi / rho)
        J[4, 3] = -2.0 * om / rho
        J[4, 4] = -2.0 * vr / rho - mu
        return J


class Wind:
    """MhdWindEnvironment::sample (src/physics/mhd_wind_environment.cpp) in Python."""

    def __init__(self, prob, data):
        self.r, self.th, self.times = prob["r"], prob["theta"], prob["times"]
        nr, nt, ns = len(self.r), len(self.th), len(self.times)
        f = data.reshape(ns, 5, nt, nr)
        self.snaps = [[f[n, k].tolist() for k in range(5)] for n in range(ns)]

    @staticmethod
    def stencil(c, x):
        if x <= c[0]:
            return 0, 0.0
        if x >= c[-1]:
            return len(c) - 2, 1.0
        i = bisect.bisect_right(c, x) - 1
        return i, (x - c[i]) / (c[i + 1] - c[i])

    def sample(self, rho, z, t):
        """(ρ_gas [kg m^-3], v_ϱ, v_φ, v_z [R*/t0], τ) at (ϱ, z) [R*], t [t0]."""
        r = math.hypot(rho, z)
        i, wr = self.stencil(self.r, r)
        j, wt = self.stencil(self.th, math.atan2(rho, z))
        ts = self.times
        if len(ts) < 2 or t <= ts[0]:
            n, w = 0, 0.0
        elif t >= ts[-1]:
            n, w = len(ts) - 2, 1.0
        else:
            n = bisect.bisect_right(ts, t) - 1
            w = (t - ts[n]) / (ts[n + 1] - ts[n])
        out = [0.0] * 5
        for snap, weight in ((self.snaps[n], 1.0 - w), (self.snaps[n + 1] if w > 0.0 else None, w)):
            if snap is None:
                continue
            for k in range(5):
                f = snap[k]
                lo, hi = f[j], f[j + 1]
                out[k] += weight * ((1 - wr) * (1 - wt) * lo[i] + wr * (1 - wt) * lo[i + 1]
                                    + (1 - wr) * wt * hi[i] + wr * wt * hi[i + 1])
        return max(0.0, out[0]), out[1], out[2], out[3], max(0.0, out[4])


class WindGrain:
    """One grain in the wind: P3 eqs. 13-15 (the gas velocity in the drag)."""

    def __init__(self, prob, wind, K, B):
        self.p, self.wind, self.K, self.B = prob, wind, K, B
        self.radial = prob["radiation"] == "radial"

    def rhs(self, t, y):
        p = self.p
        rho, phi, z, vr, om, vz = y
        dens, ur, uphi, uz, tau = self.wind.sample(rho, z, t)
        r2 = rho * rho + z * z
        r = math.sqrt(r2)
        r3 = r2 * r
        et = math.exp(-tau)
        psi = p["psi_thin"] + (p["psi_thick"] - p["psi_thin"]) * (1.0 - et)
        temp = p["t_star_k"] * math.sqrt(0.5 / r) * psi ** 0.25
        cap = p["temperature_cap_k"]
        if cap and cap > 0.0 and temp > cap:
            temp = cap
        mu = self.K * math.sqrt(temp) * dens
        att = self.B * et if self.radial else 0.0
        return [vr, om, vz,
                rho * om * om - rho / r3 - mu * (vr - ur) + att * rho / r3,
                -2.0 * vr * om / rho - mu * (om - uphi / rho),
                -z / r3 - mu * (vz - uz) + att * z / r3]


def scales(y0):
    rho = max(y0[0], 1e-6)
    v = 1.0 / math.sqrt(rho)
    return np.array([rho, 1.0, rho, v, v / rho, v])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("prefix")
    ap.add_argument("--method", default="LSODA")
    ap.add_argument("--rtol", type=float, default=1e-8)
    ap.add_argument("--atol", type=float, default=1e-10)
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--first", type=int, default=0)
    ap.add_argument("--only", type=int, default=-1)
    ap.add_argument("--out", default="")
    a = ap.parse_args()
    prob = json.load(open(a.prefix + ".json"))
    wind = grid = None
    if prob.get("model") == "mhd_wind":
        wind = Wind(prob, np.fromfile(a.prefix + ".mhd.bin", dtype=np.float64))
    else:
        grid = TauGrid(prob["grid"], np.fromfile(a.prefix + ".tau.bin", dtype=np.float64))
    grains = prob["grains"][: a.first] if a.first > 0 else prob["grains"]
    if a.only >= 0:
        grains = [prob["grains"][a.only]]
    t_end = prob["t_end"]
    times, cpu, results = [], [], []
    for rep in range(a.repeats):
        results = []
        t0 = time.perf_counter()
        c0 = time.process_time()
        for gr in grains:
            y0 = np.array(gr["y0"])
            if wind is not None:
                gg = WindGrain(prob, wind, gr["K"], gr["B"])
                jac = None
            else:
                gg = Grain(prob, grid, gr["K"], gr["B"])
                jac = gg.jac
            sol = solve_ivp(gg.rhs, (0.0, t_end), y0, method=a.method, rtol=a.rtol,
                            atol=a.atol * scales(y0), jac=jac)
            results.append({"status": "reached_t_end" if sol.status == 0 else "solver_failure",
                            "t_end": float(sol.t[-1]), "steps": len(sol.t) - 1,
                            "rhs": int(sol.nfev), "jac": int(sol.njev),
                            "y": [float(v) for v in sol.y[:, -1]], "y0": gr["y0"]})
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    out = {"contender": "scipy-" + a.method.lower(), "rtol": a.rtol, "atol": a.atol,
           "threads": 1, "n_grains": len(grains), "t_end": t_end, "times_s": times, "cpu_s": cpu,
           "steps": sum(r["steps"] for r in results), "rhs": sum(r["rhs"] for r in results),
           "jac": sum(r["jac"] for r in results), "grains": results}
    text = json.dumps(out)
    if a.out:
        open(a.out, "w").write(text)
    else:
        print(text)


if __name__ == "__main__":
    sys.exit(main())
