"""Hover root pitch (twist zero) for a thrust, from J-GenHel's rotor formulas (GenHel.jl,
H60_constants.jl; U. Saetti, J. Horn, MIT licence), written apart from the model's code: the
independent number of tests/validation_collective_reference.rs and docs/rotor.md ("Collective
against GENHEL"). Uniform Pitt-Peters hover inflow lambda0 = sqrt(C_T/2), coning from the
flap-moment balance, the shipped GenHel SC1095 / SC1094R8 (alpha, Mach) tables. US units as
J-GenHel. Run: python3 collective_jgenhel_hover.py [thrust_lbf]"""

import csv
import math
import os
import sys

D = (
    os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "crates", "uh60", "data")
    + os.sep
)


def table(f):
    t = {}
    for r in csv.DictReader(open(D + f)):
        t[(float(r["alpha_deg"]), round(float(r["mach"]), 1))] = float(r["cl"])
    return t


T95 = table("airfoil_sc1095_genhel_alpha32_mach.csv")
T94 = table("airfoil_sc1094r8_genhel_alpha32_mach.csv")


def cl2(t, a, m):
    a = max(-32, min(32, a))
    m = max(0, min(1, m))
    a0 = min(30.0, 2 * math.floor(a / 2))
    m0 = min(0.9, round(math.floor(m * 10 + 1e-9) / 10, 1))
    fa = (a - a0) / 2
    fm = (m - m0) / 0.1

    def g(aa, mm):
        return t[(aa, round(mm, 1))]

    return (
        (1 - fa) * (1 - fm) * g(a0, m0)
        + fa * (1 - fm) * g(a0 + 2, m0)
        + (1 - fa) * fm * g(a0, m0 + 0.1)
        + fa * fm * g(a0 + 2, m0 + 0.1)
    )


TX = [0.05 * i for i in range(21)]
TT = [
    0.0,
    0.0,
    0.0,
    0.0,
    -0.15,
    -0.95,
    -1.80,
    -2.75,
    -3.55,
    -4.40,
    -5.30,
    -6.15,
    -7.10,
    -7.90,
    -8.80,
    -9.65,
    -10.30,
    -10.75,
    -12.30,
    -13.10,
    -10.9,
]


def interp(x, xs, ys):
    if x <= xs[0]:
        return ys[0]
    for k in range(1, len(xs)):
        if x <= xs[k]:
            f = (x - xs[k - 1]) / (xs[k] - xs[k - 1])
            return ys[k - 1] + f * (ys[k] - ys[k - 1])
    return ys[-1]


LAYX = [0.1925, 0.4658, 0.4969, 0.7216, 0.7316, 0.8230, 0.8540, 0.8629, 0.8729, 1.0]
LAYW = [0, 0, 1, 1, 1, 1, 0, 0, 0, 0]


def hover(
    theta0_deg,
    nseg=10,
    sc1094=False,
    tiploss=1.0,
    twist_coord="(r-e)/R",
    kappa=1.0,
    R=26.83,
    OMEGA=27.0,
    RHO=0.002378,
    VS=1135.0,
    e_ft=1.25,
    spar=2.25,
    chord=1.73,
):
    e = e_ft / R
    x0 = (e_ft + spar) / R
    # J-GenHel segment layout: control points halve the annulus area
    r = []
    d = []
    rin = []
    for i in range(nseg):
        ro = math.sqrt((i + 1) * (1 - x0**2) / nseg + x0**2)
        ri = math.sqrt(i * (1 - x0**2) / nseg + x0**2)
        r.append(math.sqrt((ro * ro + ri * ri) / 2))
        d.append(ro - ri)
        rin.append(ri)
    MB, IB, G = 86.7, 1512.6, 32.17
    lam = 0.05
    beta = 0.05
    for _it in range(200):
        T = 0
        Mf = 0
        for rr, dd, ri in zip(r, d, rin, strict=False):
            xs = rr - e
            xt = {"(r-e)/R": xs, "r/R": rr}[twist_coord]
            th = math.radians(theta0_deg + interp(xt, TX, TT))
            ut = e + xs * math.cos(beta)
            up = -kappa * lam * math.cos(beta)
            a = math.degrees(math.atan2(ut * math.tan(th) + up, ut - up * math.tan(th)))
            M = math.hypot(ut, up) * OMEGA * R / VS
            w = interp(rr, LAYX, LAYW) if sc1094 else 0.0
            cl = (1 - w) * cl2(T95, a, M) + w * cl2(T94, a, M)
            # tip loss as the model: lift only inboard of B R
            lf = min(1, max(0, (tiploss - ri) / dd))
            utot = math.hypot(ut, up)
            # lift part of J-GenHel's Fp; its CD*Up part is ~0.2 % of it in hover and left out
            fp = 0.5 * RHO * OMEGA**2 * R**3 * chord * utot * (cl * lf * ut) * dd
            T += fp * math.cos(beta)
            Mf += R * xs * fp
        T *= 4
        ct = T / (math.pi * RHO * OMEGA**2 * R**4)
        lam = 0.5 * lam + 0.5 * math.sqrt(max(ct, 1e-8) / 2)
        # flap balance (J-GenHel beta_ddot = 0 in hover, zeta = 0)
        bnew = math.asin(
            max(
                -1,
                min(
                    1,
                    (Mf - MB * G * math.cos(beta)) / (OMEGA**2 * (IB * math.cos(beta) + MB * e_ft)),
                ),
            )
        )
        beta = 0.5 * beta + 0.5 * bnew
    return T, lam, math.degrees(beta)


def solve(target_lb, **kw):
    lo, hi = 8.0, 26.0
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        if hover(mid, **kw)[0] < target_lb:
            lo = mid
        else:
            hi = mid
    T, lam, b = hover(0.5 * (lo + hi), **kw)
    return 0.5 * (lo + hi), lam, b


if __name__ == "__main__":
    tgt = float(sys.argv[1]) if len(sys.argv) > 1 else 16359
    for label, kw in [
        ("J-GenHel: 10 seg, SC1095, no tip loss, (r-e)/R", {}),
        ("  + 20 segments", dict(nseg=20)),
        ("  + SC1094R8 on 0.47-0.85 R", dict(nseg=20, sc1094=True)),
        ("  + tip loss B=0.97 (= model set)", dict(nseg=20, sc1094=True, tiploss=0.97)),
        ("J-GenHel, twist at r/R", dict(twist_coord="r/R")),
        ("J-GenHel, kappa 1.15 on lambda", dict(kappa=1.15)),
        (
            "model set, ISA sea-level air",
            dict(nseg=20, sc1094=True, tiploss=0.97, VS=340.294 / 0.3048, RHO=1.225 * 0.00194032),
        ),
    ]:
        th, lam, b = solve(tgt, **kw)
        print(f"{label:<45s} theta0 {th:.2f} deg  lambda0 {lam:.4f}  beta0 {b:.2f} deg")
