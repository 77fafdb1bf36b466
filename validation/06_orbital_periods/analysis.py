"""Validation case 6: Keplerian orbital periods in physical units (Herbig Ae, T Tau)."""
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "common"))
import vcommon as vc  # noqa: E402

C = 20.0
# IAU 2015 nominal values, independent of the C++ code's copy.
GM_SUN = 1.32712440018e20   # m^3 s^-2
R_SUN = 6.957e8             # m
# (label, toml, grain label, rho [R*], quoted period [d], quoted source, literature tolerance)
CHECKS = [
    ("Herbig Ae, R_in", "herbig_ae.toml", "R_in", 44.28, 67.0, "P3: 67 d ('67-68 d')", 0.02),
    ("T Tau, 6.38 R*", "t_tau.toml", "R_in_thick", 6.38, 7.47, "0.464 (R/R*)^1.5 d = 7.47 d",
     0.005),
    ("T Tau, 20 R*", "t_tau.toml", "current_sheet", 20.0, 41.5, "0.464 (R/R*)^1.5 d = 41.5 d",
     0.005),
]


def measured_period_days(tr, t0_s):
    """Least-squares slope of phi(t) (t in days from the file) -> P = 2 pi / slope."""
    t_days = tr.t * t0_s / vc.DAY_S
    slope = np.polyfit(t_days, tr.phi, 1)[0]
    return 2 * math.pi / slope


def body(case):
    args = case.args
    runs = {}
    rows, worst, all_pass, obtained, expected = [], 0.0, True, [], []
    rtol = None
    for label, toml_name, grain, rho, quoted, source, lit_tol in CHECKS:
        toml = vc.case_toml(args, toml_name)
        if toml_name not in runs:
            runs[toml_name] = vc.Run(vc.run_dustflow(args, toml, toml_name[:-5]))
        run = runs[toml_name]
        cfg = vc.load_toml(toml)
        rtol = cfg["integrator"]["rtol"]
        star = cfg["star"]
        r_m = rho * star["radius_rsun"] * R_SUN
        p_iau = 2 * math.pi * math.sqrt(r_m ** 3 / (star["mass_msun"] * GM_SUN)) / vc.DAY_S
        tr = run.by_label(grain)
        p = measured_period_days(tr, run.t0)
        err = abs(p - p_iau) / p_iau
        lit = abs(p - quoted) / quoted
        ok = err <= C * rtol and lit <= lit_tol and tr.status_name == "reached_t_end"
        all_pass &= ok
        worst = max(worst, err)
        obtained.append("%.4f" % p)
        expected.append("%.4f" % p_iau)
        rows.append([label, rho, "%.6f" % p, "%.6f" % p_iau, err, "%.2f (%s)" % (quoted, source),
                     "%.2f %%" % (100 * lit), "%.1f %%" % (100 * lit_tol), ok])
    case.set_row("Kepler period [d] at 44.28 (HAe), 6.38, 20 R* (TTau)",
                 " / ".join(expected) + " (IAU)", " / ".join(obtained), worst, C * rtol,
                 all_pass)
    t_tau = runs["t_tau.toml"]
    coeff = 2 * math.pi * t_tau.t0 / vc.DAY_S
    case.note("The period is measured from the output file alone: the slope of phi(t) with t "
              "in days, over two or more circular orbits in drag-free point-mass gravity "
              "(rtol = %g). 'IAU' is 2 pi sqrt(r^3/GM) computed here with the IAU 2015 nominal "
              "GM_sun and R_sun; it must agree to C rtol (C = %g). Against the quoted "
              "literature values: with IAU constants the Herbig Ae period at R_in is 68.26 d, "
              "1.9 %% above P3's 67 d (docs/model.md §1: 68.3 d); the T Tau coefficient "
              "is %.4f d, not 0.464 d, so 41.44 d at 20 R* against the quoted 41.5 d. The "
              "constants are not adjusted; the literature tolerance states how far the "
              "quoted, rounded values may lie." % (rtol, C, coeff))
    case.table("Periods", ["orbit", "rho [R*]", "P dustflow [d]", "P IAU [d]", "rel err",
                           "quoted [d]", "diff from quoted", "literature tol", "pass"], rows)
    fig, ax = vc.plt.subplots(figsize=(6, 4))
    rr = np.logspace(0.5, 2, 50)
    ax.loglog(rr, coeff * rr ** 1.5, "k-", lw=0.8, label="T Tau %.4f (R/R*)^1.5 d" % coeff)
    hae = runs["herbig_ae.toml"]
    ax.loglog(rr, 2 * math.pi * hae.t0 / vc.DAY_S * rr ** 1.5, "k--", lw=0.8,
              label="Herbig Ae (IAU)")
    for (label, _, grain, rho, quoted, _, _), obt in zip(CHECKS, obtained):
        ax.plot(rho, float(obt), "o", label=label + " dustflow")
        ax.plot(rho, quoted, "x", color="r")
    ax.set(xlabel="rho [R*]", ylabel="P [d]", title="Keplerian periods (x: quoted)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(case.plot_path(), dpi=110)


if __name__ == "__main__":
    vc.run_case(vc.parse_args(), 6, "Orbital periods in physical units", body)
