"""docs/results.md from results/<scenario>/summary.json and its signals (Parquet or CSV): the
numbers of every scenario, the cross-run figures, and each expectation of the scenario spec
checked against the runs (agreements and disagreements alike)."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np

from spanmorph_runner import figures
from spanmorph_runner.eigen import NOMINAL_RADIUS_FT
from spanmorph_runner.output import read_signals
from spanmorph_runner.units import DEG_PER_RAD

# Scenarios whose per-run figures are copied beside the report (the others stay in results/).
PRIMARY = ["cruise40-retract", "cruise40-extend", "hover-retract-pi", "hover-retract-pii"]
RUN_HINT = "run `python -m spanmorph_runner run --all`"
RUN_FIGURES = [
    "radius_thrust_torque",
    "controls",
    "attitudes",
    "flapping",
    "ground_speeds",
    "heading",
    "rpm",
    "rotor_disk",
]


CALIBRATION = {
    "theta0_deg": 15.6,
    "theta1s_deg": -3.38,
    "theta1c_deg": 1.74,
    "theta0TR_deg": 13.80,
    "phi_deg": -1.12,
    "theta_deg": 2.35,
    "P_induced_hp": 853.9,
    "P_profile_hp": 340.7,
    "P_total_hp": 1194.6,
}

# docs/controller.md, "Closed loop with the nonlinear vehicle": largest altitude change, m, time, s.
DIRECT = {
    "cruise40-retract-60s-pi": (8.48, 100.0),
    "cruise40-retract-60s-pii": (2.56, 84.0),
    "cruise40-extend-60s-pi": (7.04, 118.0),
    "cruise40-extend-60s-pii": (1.88, 79.0),
}

# A designed root counts as held when some pole stays this close to it at every radius, 1/s:
# a tenth of the spacing of the closest designed roots (-0.4 and -0.5).
EIGEN_HELD_PER_S = 0.01
# Designed slow closed-loop roots (docs/controller.md, "Default models and the closed loop"):
# the report says how far the nearest pole is from each at the worst radius.
EIGEN_DESIGNED_ROOTS = {
    -0.1: "heave PII root",
    -0.4: "outer loop, double",
    -0.75: "roll and pitch error roots, double",
}

NOTES = [
    "Notes on the disagreements:",
    "",
    "- *Extension collective, first down then up*: the study attributes the late rise to the",
    "  washed-out extended tips reaching negative angle of attack. The model has the mechanism",
    "  but a small effect. Trimmed alone at 40 kt (`spanmorph trim`), the collective falls from",
    "  31.27 % (theta0 15.00 deg) at 26.8 ft to a minimum of 27.02 % (14.34 deg) at 30.5-31.0 ft",
    "  and rises again to 27.19 % (14.36 deg) at 31.5 ft; the tips (r/R > 0.9) go to negative",
    "  angle of attack over the advancing side as the span grows (`spanmorph disk`: mean -0.6,",
    "  -2.3, -2.7 deg at 26.8, 30.5, 31.5 ft; share of tip samples below zero 0.31, 0.94, 1.00).",
    "  The rise is 4 % of the fall because the larger disk keeps cutting the induced velocity",
    "  (induced power 788 -> 559 hp) faster than the washed-out tips lose lift; the closed loop",
    "  follows the trims (the 0.04 deg rise in the table above). How large the study's rise is",
    "  depends on its tip twist and airfoil data at the extended span, which the study does not",
    "  give; nothing is tuned here.",
    "- *Heading within 1 deg*: with the paper's pure PI on yaw-rate error the heading ended 0.7",
    "  to 1.3 deg off after a morph (the rate integral is the heading change and must hold the",
    "  pedal offset the morph needs); the controller's heading hold (`yaw.headingGain`, 0.5 1/s,",
    "  docs/controller.md) removes the offset: worst heading errors are now in the table below.",
    "",
]


def _table_section(table: Path, heading: str, *prose: str) -> list[str]:
    """`## heading`, its prose and the table another command wrote to `table`; nothing when that
    table was not made."""
    if not table.is_file():
        return []
    return [f"## {heading}", "", *prose, "", table.read_text().rstrip(), ""]


def _acceptance_section(results: Path) -> list[str]:
    """The acceptance grid's table (`results/acceptance/acceptance.md`, written by
    `python -m spanmorph_runner --out results/acceptance acceptance`), when it was flown."""
    return _table_section(
        results / "acceptance" / "acceptance.md",
        "Acceptance grid",
        "The shipped SSP with only the vehicle's start values (airspeed, gross weight, 200 ft,",
        "26.8 ft), the actuator's profile (to 22.8 or 31.5 ft over 30 or 60 s from t = 30 s) and",
        "PII heave set, flown 180 s (`spanmorph_runner.acceptance`). Bounds: altitude loss",
        "<= 20 ft, ground speeds within 2 kt, heading within 2 deg, rotor speed within 2 %.",
        "A failed case's cell names the physical limits the aircraft reached (rotor stall, the",
        "throttle at full: `spanmorph_runner/diagnosis.py`). The 60 kt / 20,000 lb retractions to",
        "22.8 ft fail at the retracted rotor's thrust limit (it trims up to 20,050 lb there):",
        'docs/controller.md, "The stall edge".',
    )


def _study_models_section(results: Path) -> list[str]:
    """The shipped scenarios flown with the study's fixed models against the scheduled default
    (`results/study-models/comparison.md`), when it was made."""
    return _table_section(
        results / "study-models" / "comparison.md",
        "The study's fixed models against the scheduled inversion",
        "The scenarios above fly the controller's default, the inversion scheduled over airspeed",
        "and (extension side) radius. The study flew one fixed model (40 kt, or hover, at",
        "26.8 ft): `--controller-model study-40kt` / `study-hover` (`model.inversion` 2 / 3)",
        "flies them so, and gives the study's results.",
    )


class ReportError(RuntimeError):
    """Results that no report can be written from (nothing is written then)."""


def _load(results: Path) -> dict[str, dict]:
    if not results.is_dir():
        raise ReportError(f"no results folder {results}: {RUN_HINT} first")
    out = {}
    for p in sorted(results.glob("*/summary.json")):
        try:
            out[p.parent.name] = json.loads(p.read_text())
        except ValueError as e:
            raise ReportError(f"{p}: not a summary the runner wrote ({e})") from e
    if not out:
        raise ReportError(f"no runs in {results}: {RUN_HINT} first")
    return out


def missing(results: Path, runs: dict[str, dict], expected: list[str]) -> list[str]:
    """What the report lacks, one line each: the expected scenarios that were not run, and the
    figures a run does not have (a run that is there, a file that is not)."""
    lines = [
        f"no run of {n} (run `python -m spanmorph_runner run {n}`)"
        for n in expected
        if n not in runs
    ]
    for name in runs:
        lines += [
            f"run {name} has no figure {f}.png"
            for f in RUN_FIGURES
            if not (results / name / f"{f}.png").is_file()
        ]
    return lines


def _series(results: Path, name: str, columns: list[str]) -> dict[str, np.ndarray]:
    header, data = read_signals(results / name)
    idx = {h.split(" [")[0]: i for i, h in enumerate(header)}
    return {c: data[:, idx[c]] for c in ["time"] + columns}


def _fmt(v: float, d: int = 2) -> str:
    return f"{v:.{d}f}"


def _check(rows: list, what: str, ok: bool | None, observed: str, cause: str = "") -> None:
    verdict = "n/a (not run)" if ok is None else ("agrees" if ok else "**disagrees**")
    rows.append(f"| {what} | {observed} | {verdict} |" + (f" {cause}" if cause else ""))


def _delta(s: dict, key: str) -> float:
    return s["trim_end"][key] - s["trim_start"][key]


def _eigen_json(folder: Path, loop: str, cond: str) -> dict | None:
    p = folder / f"{loop}_loop_eigenvalues_{cond}.json"
    return json.loads(p.read_text()) if p.is_file() else None


def _nearest_distance(root: float, poles: list) -> float:
    return float(np.min(np.abs(np.asarray([complex(re, im) for re, im in poles]) - root)))


def _cell(row: dict | None, key: str, fmt: str) -> str:
    return "n/a" if row is None or row.get(key) is None else format(row[key], fmt)


def _condition_label(cond: str) -> str:
    return cond.replace("kt", " kt")


def _eigen_table(cond: str, o: dict | None, c: dict | None) -> list[str]:
    rows: dict[float, dict] = {}
    for doc, loop in ((o, "open"), (c, "closed")):
        for r in (doc or {}).get("table", []):
            rows.setdefault(r["radius_ft"], {})[loop] = r
    lines = [
        f"{_condition_label(cond)}: largest real part (1/s) and least damping ratio "
        "(of every closed-loop pole; of those below 1 rad/s) per radius.",
        "",
        "| R_span, ft | open loop: max real | closed loop: max real | closed: least damping "
        "| closed: least damping, below 1 rad/s |",
        "|---|---|---|---|---|",
    ]
    for r, t in sorted(rows.items()):
        op, cl = t.get("open"), t.get("closed")
        lines.append(
            f"| {r:.1f} | {_cell(op, 'max_real_per_s', '+.4f')} "
            f"| {_cell(cl, 'max_real_per_s', '+.4f')} | {_cell(cl, 'min_damping_ratio', '.2f')} "
            f"| {_cell(cl, 'min_damping_ratio_low_frequency', '.2f')} |"
        )
    return lines + [""]


def _eigen_finding(cond: str, o: dict | None, c: dict) -> str:
    """What the closed-loop numbers show, read from them (not written in advance)."""
    worst = max(c["table"], key=lambda r: r["max_real_per_s"])
    label = _condition_label(cond)
    if worst["max_real_per_s"] < 0.0:
        text = (
            f"{label}: every closed-loop eigenvalue has a negative real part at every radius "
            f"(largest {worst['max_real_per_s']:+.4f} 1/s, at {worst['radius_ft']:.1f} ft)"
        )
    else:
        text = (
            f"{label}: **an unstable closed-loop root**, {worst['max_real_per_s']:+.4f} 1/s at "
            f"{worst['radius_ft']:.1f} ft"
        )
    moves = {
        root: max(_nearest_distance(root, p) for p in c["eigenvalues"].values())
        for root in EIGEN_DESIGNED_ROOTS
    }
    for root, d in moves.items():
        what = EIGEN_DESIGNED_ROOTS[root]
        if d < EIGEN_HELD_PER_S:
            text += f"; a pole stays within {d:.2g} 1/s of the designed {root} ({what})"
        else:
            text += (
                f"; the designed {root} ({what}) moves: the nearest pole is up to {d:.2f} 1/s away"
            )
    key = "min_damping_ratio_low_frequency"
    damped = [r for r in c["table"] if r[key] is not None]
    if damped:
        lo, hi = min(damped, key=lambda r: r[key]), max(damped, key=lambda r: r[key])
        text += (
            f"; the least damping ratio below 1 rad/s is {hi[key]:.2f} at {hi['radius_ft']:.1f} "
            f"ft and {lo[key]:.2f} at {lo['radius_ft']:.1f} ft"
        )
    open_re = [r["max_real_per_s"] for r in (o or {}).get("table", [])]
    if open_re and min(open_re) > 0.0:
        text += (
            "; the open-loop vehicle is unstable at every radius (largest real part "
            f"{min(open_re):+.3f} to {max(open_re):+.3f} 1/s)"
        )
    return text + "."


def _eigen_section(folder: Path, fig_dir: Path) -> list[str]:
    """Open- and closed-loop figures per condition, the per-radius table, what they show."""
    lines = ["## Eigenvalues vs R_span", ""]
    conds = sorted(
        {p.stem.rsplit("_", 1)[1] for p in folder.glob("*_loop_eigenvalues_*.json")},
        key=lambda c: (c == "hover", c),
    )
    if not conds:
        return lines + ["Not computed: run `python -m spanmorph_runner eigen` first.", ""]
    lines += [
        "Written by `python -m spanmorph_runner eigen`. Open loop: the vehicle trimmed and",
        "linearised by `spanmorph linearize` at each radius (eigenvalues of the full A matrix).",
        "Closed loop: `spanmorph robustness`, the controller with the gains and options the",
        "controller FMU ships (outer loop on, PII heave) built on the reduced model at",
        f"{NOMINAL_RADIUS_FT} ft (the radius of the FMU's inversion models) and closed around the",
        "reduced (8-state) vehicle model linearised at each radius. That analysis is linear and",
        "leaves out what the reduced plant has no state for: rotor speed (the governor) and",
        "heading (the heading hold, `yaw.headingGain`), so its yaw axis is the pure PI.",
        "",
    ]
    findings = []
    for cond in conds:
        o, c = _eigen_json(folder, "open", cond), _eigen_json(folder, "closed", cond)
        for loop in ("open", "closed"):
            png = folder / f"{loop}_loop_eigenvalues_{cond}.png"
            if png.is_file():
                shutil.copyfile(png, fig_dir / png.name)
                lines += [f"![{png.stem}](results/{png.name})", ""]
        lines += _eigen_table(cond, o, c)
        if c:
            findings.append(_eigen_finding(cond, o, c))
    return lines + [x for f in findings for x in (f, "")]


def _sweep_section(folder: Path, fig_dir: Path) -> list[str]:
    """The trim sweeps of `python -m spanmorph_runner sweep`, one figure each."""
    from spanmorph_runner import sweep

    lines = ["## Trim sweeps", ""]
    found = [
        (stem, title)
        for stem, _, _, _, title in sweep.REPORT_SWEEPS
        if (folder / f"{stem}.png").is_file() and (folder / f"{stem}.csv").is_file()
    ]
    if not found:
        return lines + ["Not computed: run `python -m spanmorph_runner sweep` first.", ""]
    lines += [
        "Written by `python -m spanmorph_runner sweep`: `spanmorph sweep` (the vehicle library's",
        "trim, the study aircraft, level flight, zero sideslip) drawn by `spanmorph_runner.sweep`;",
        "`python/plots/sweep.py` draws any other sweep CSV.",
        "",
    ]
    for stem, title in found:
        shutil.copyfile(folder / f"{stem}.png", fig_dir / f"{stem}.png")
        data = sweep.read(folder / f"{stem}.csv")
        lines += [f"![{title}](results/{stem}.png)", "", f"{title}: {sweep.summary(data)}.", ""]
    return lines


def write_report(
    results: Path, doc: Path, ssp: Path, expected: list[str] = ()
) -> tuple[Path, list[str]]:
    """docs/results.md from `results`, and what it lacks (`missing`: the `expected` scenarios
    not run, the figures of a run not there), which the document lists too."""
    runs = _load(results)
    gaps = missing(results, runs, list(expected))
    fig_dir = doc.parent / "results"
    fig_dir.mkdir(parents=True, exist_ok=True)
    lines = [
        "# Closed-loop span-morphing results",
        "",
        "Generated by `python -m spanmorph_runner report` from `results/` (written by",
        "`python -m spanmorph_runner run --all`); do not edit by hand. Every run: the three",
        "FMUs of",
        f"`dist/{ssp.name}` flown by the runner through fmpy, 0.01 s communication step, 180 s,",
        "pilot commands zero (the controller holds the trim ground speeds, vertical speed and",
        "heading), morph from t = 30 s with the actuator's smooth ramp (1 - cos(pi s))/2.",
        "Trim tables: the vehicle FMU trimmed alone at the start and at the end radius (its own",
        "trim at exit-initialisation), and the closed-loop state at the end of the run.",
        "",
    ]
    if gaps:
        lines += ["Missing from this report:", "", *[f"- {g}" for g in gaps], ""]
    lines += [
        "## Summary of every scenario",
        "",
        "| scenario | max alt. loss, ft | at t, s | final alt. error, ft "
        "| worst V_long / V_lat error, kt | worst V_vert error, ft/min "
        "| worst heading error, deg | RPM excursion, rpm | thrust / initial |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for name, s in runs.items():
        g, r = s["worst_ground_speed_error_kt"], s["rpm_excursion"]
        if s.get("status", "ok") == "failed":  # a departed flight: its numbers up to then
            name = f"{name} (FAILED: {s['failure']['reason']})"
        lines.append(
            f"| {name} | {_fmt(s['max_altitude_loss_ft'])} "
            f"| {_fmt(s['max_altitude_loss_time_s'], 1)} | "
            f"{s['final_altitude_error_ft']:+.2f} | {g['longitudinal']:.3f} / {g['lateral']:.3f} | "
            f"{g['vertical_ft_per_min']:.1f} | {s['worst_heading_error_deg']:.3f} | "
            f"{r['min_rpm']:+.2f} / {r['max_rpm']:+.2f} | "
            f"{s['thrust_over_initial']['min']:.4f} .. {s['thrust_over_initial']['max']:.4f} |"
        )
    lines.append("")

    lines += _acceptance_section(results)
    lines += _study_models_section(results)
    # Cross-run figures.
    lines += ["## Comparisons", ""]
    pairs = [
        (
            "hover_pi_vs_pii.png",
            "Hover retraction 26.8 -> 22.8 ft in 60 s: PI vs PII heave",
            ["hover-retract-pi", "hover-retract-pii"],
        ),
        (
            "cruise40_retract_pi_vs_pii.png",
            "40 kt retraction in 60 s: PI vs PII heave",
            ["cruise40-retract-60s-pi", "cruise40-retract-60s-pii"],
        ),
    ]
    # The three morph rates of each morph and heave compensator.
    pairs += [
        (
            f"cruise40_{morph}_rates_{heave}.png",
            f"40 kt {noun} over 30, 60, 90 s ({heave.upper()})",
            [f"cruise40-{morph}-{d}s-{heave}" for d in (30, 60, 90)],
        )
        for morph, noun in (("retract", "retraction"), ("extend", "extension"))
        for heave in ("pii", "pi")
    ]
    for file, title, names in pairs:
        have = [n for n in names if n in runs]
        if not have:
            continue
        curves = []
        for n in have:
            d = _series(results, n, ["vehicle.altitude"])
            curves.append((n, d["time"], d["vehicle.altitude"]))
        figures.altitude_overlay(fig_dir / file, curves, title)
        lines += [f"![{title}](results/{file})", ""]

    lines += _eigen_section(results / "eigen", fig_dir)
    lines += _sweep_section(results / "sweep", fig_dir)
    have = [k for k in DIRECT if k in runs]
    if have:
        lines += [
            "## Cross-check: co-simulation against the direct closed loop",
            "",
            "`docs/controller.md` flies the same morphs with the vehicle library and the",
            "controller library in one Rust loop (no FMI, vehicle RK4 at 3.3 ms instead of",
            "the FMU's 7.5 ms). Largest altitude loss, ft (m converted) and its time. The direct",
            "numbers are those recorded in docs/controller.md; the vehicle's rotor model changed",
            "after some of them were taken, so part of any difference is that change, not the",
            "co-simulation. The direct loop inverts the study's fixed 40 kt model; the",
            "co-simulation rows fly the scheduled default, which on the extensions inverts the",
            "31.5 ft model (the study-model flights are in the comparison section above).",
            "",
            "| scenario | direct loop | co-simulation (this report) |",
            "|---|---|---|",
        ]
        for k in have:
            m, t = DIRECT[k]
            s = runs[k]
            lines.append(
                f"| {k} | {m / 0.3048:.2f} at {t:.0f} s | "
                f"{s['max_altitude_loss_ft']:.2f} at {s['max_altitude_loss_time_s']:.0f} s |"
            )
        lines.append("")

    # Expectations.
    lines += [
        "## What the physics shows against `scenarios.md`",
        "",
        "| expectation | observed | verdict |",
        "|---|---|---|",
    ]
    ret, ext = runs.get("cruise40-retract"), runs.get("cruise40-extend")
    checks: list[str] = []
    if ret:
        for key, label in [
            ("theta0_deg", "retraction: collective up"),
            ("beta0_deg", "retraction: coning up"),
            ("theta0TR_deg", "retraction: tail-rotor collective up"),
            ("torque_lbfft", "retraction: main-rotor torque up"),
            ("P_induced_hp", "retraction: induced power up"),
            ("P_total_hp", "retraction: total power up"),
        ]:
            d = _delta(ret, key)
            _check(
                checks,
                label,
                d > 0,
                f"{ret['trim_start'][key]:.2f} -> {ret['trim_end'][key]:.2f} ({key})",
            )
        d = _delta(ret, "P_profile_hp")
        _check(
            checks,
            "retraction: profile power down",
            d < 0,
            f"{ret['trim_start']['P_profile_hp']:.1f} -> {ret['trim_end']['P_profile_hp']:.1f} hp",
        )
        t = ret["thrust_over_initial"]
        _check(
            checks,
            "retraction: thrust stays near weight (within 3 %)",
            t["min"] > 0.97 and t["max"] < 1.03,
            f"thrust / initial {t['min']:.4f} .. {t['max']:.4f}",
        )
    if ext:
        for key, label, sign in [
            ("P_induced_hp", "extension: induced power down", -1),
            ("P_profile_hp", "extension: profile power up", 1),
            ("P_total_hp", "extension: total power up", 1),
            ("beta0_deg", "extension: coning down", -1),
        ]:
            d = _delta(ext, key)
            _check(
                checks,
                label,
                d * sign > 0,
                f"{ext['trim_start'][key]:.2f} -> {ext['trim_end'][key]:.2f} ({key})",
            )
        d = _series(results, "cruise40-extend", ["vehicle.rotor.theta0"])
        th0 = d["vehicle.rotor.theta0"] * DEG_PER_RAD
        i_min = int(np.argmin(th0))
        i_reb = i_min + int(np.argmax(th0[i_min:]))
        rebound = th0[i_reb] - th0[i_min]
        # 0.1 deg: a rise a reader can see on the paper's collective plot, well above the
        # 0.01 deg settling ripple of the closed loop.
        _check(
            checks,
            "extension: collective first down, then up again (rise over 0.1 deg)",
            bool(th0[i_min] < th0[0] - 0.1 and rebound > 0.1),
            f"theta0 {th0[0]:.2f} -> min {th0[i_min]:.2f} at {d['time'][i_min]:.0f} s "
            f"-> {th0[i_reb]:.2f} at {d['time'][i_reb]:.0f} s (rise {rebound:.3f}) "
            f"-> end {th0[-1]:.2f} deg",
        )
    if ret and ext:
        dr, de = _delta(ret, "P_total_hp"), _delta(ext, "P_total_hp")
        _check(
            checks,
            "extension raises total power more than retraction",
            de > dr,
            f"retraction {dr:+.1f} hp, extension {de:+.1f} hp",
        )
        for key in ("theta1s_deg", "theta1c_deg", "phi_deg", "theta_deg"):
            a, b = _delta(ret, key), _delta(ext, key)
            _check(
                checks,
                f"opposite sense retraction / extension: {key}",
                a * b < 0,
                f"retraction {a:+.3f}, extension {b:+.3f}",
            )
    for cond, pi, pii in [
        ("hover", "hover-retract-pi", "hover-retract-pii"),
        ("40 kt", "cruise40-retract-60s-pi", "cruise40-retract-60s-pii"),
    ]:
        if pi in runs and pii in runs:
            a, b = runs[pi], runs[pii]
            _check(
                checks,
                f"{cond}: PII ends with a smaller altitude error than PI",
                abs(b["final_altitude_error_ft"]) < abs(a["final_altitude_error_ft"]),
                f"PI {a['final_altitude_error_ft']:+.2f} ft, "
                f"PII {b['final_altitude_error_ft']:+.2f} ft",
            )
            _check(
                checks,
                f"{cond}: PII holds altitude better (smaller maximum loss)",
                b["max_altitude_loss_ft"] < a["max_altitude_loss_ft"],
                f"PI {a['max_altitude_loss_ft']:.2f} ft, PII {b['max_altitude_loss_ft']:.2f} ft",
            )
    for kind in ("retract", "extend"):
        names = [f"cruise40-{kind}-{d}s-pii" for d in (30, 60, 90)]
        if all(n in runs for n in names):
            losses = [runs[n]["max_altitude_loss_ft"] for n in names]
            _check(
                checks,
                f"{kind} (PII): transient loss shrinks as the morph gets slower",
                losses[0] > losses[1] > losses[2],
                "30/60/90 s: " + " / ".join(f"{x:.2f}" for x in losses) + " ft",
            )
        names = [f"cruise40-{kind}-{d}s-pi" for d in (30, 60, 90)]
        if all(n in runs for n in names):
            err = [runs[n]["final_altitude_error_ft"] for n in names]
            _check(
                checks,
                f"{kind} (PI): a steady altitude error remains after the morph "
                "(over 5 ft, any rate)",
                all(abs(e) > 5.0 for e in err),
                "30/60/90 s final error: " + " / ".join(f"{x:+.2f}" for x in err) + " ft "
                "(with PI the largest loss is this steady error, so it does not depend on rate)",
            )
    for name, s in runs.items():
        g = s["worst_ground_speed_error_kt"]
        ok = g["longitudinal"] < 1.0 and g["lateral"] < 1.0 and s["worst_heading_error_deg"] < 1.0
        _check(
            checks,
            f"{name}: ground speeds within 1 kt, heading within 1 deg",
            ok,
            f"{g['longitudinal']:.3f} / {g['lateral']:.3f} kt, "
            f"{s['worst_heading_error_deg']:.3f} deg",
        )
    lines += checks + [""] + NOTES
    lines += [
        "| scenario | worst heading error, deg | heading offset at the end, deg |",
        "|---|---|---|",
    ]
    for name, s in runs.items():
        lines.append(
            f"| {name} | {s['worst_heading_error_deg']:.3f} | "
            f"{s.get('final_heading_error_deg', float('nan')):+.3f} |"
        )
    lines.append("")
    if ret:
        lines += [
            "",
            "## Calibration point (40 kt, 18,300 lb, 26.8 ft)",
            "",
            "The vehicle FMU's own trim at the start of `cruise40-retract` against the study's",
            "model trim (scenarios.md); no factor is tuned to these numbers.",
            "",
            "| quantity | study | this model | difference |",
            "|---|---|---|---|",
        ]
        for key, paper in CALIBRATION.items():
            ours = ret["trim_start"][key]
            lines.append(f"| {key} | {paper:.2f} | {ours:.2f} | {ours - paper:+.2f} |")
        lines.append("")

    # Per scenario: trim tables and figures.
    lines += ["## Per scenario", ""]
    for name, s in runs.items():
        lines += [
            f"### {name}",
            "",
            s["description"],
            "",
            "| quantity | trim at start radius | trim at end radius | closed loop at end |",
            "|---|---|---|---|",
        ]
        for k in s["trim_start"]:
            lines.append(
                f"| {k} | {s['trim_start'][k]:.2f} | {s['trim_end'].get(k, float('nan')):.2f} | "
                f"{s['closed_loop_end'].get(k, float('nan')):.2f} |"
            )
        lines.append("")
        if name not in PRIMARY:
            lines += [f"Figures: `results/{name}/*.png`.", ""]
            continue
        dst = fig_dir / name
        dst.mkdir(exist_ok=True)
        figs = []
        for f in RUN_FIGURES:
            src = results / name / f"{f}.png"
            if src.exists():
                shutil.copyfile(src, dst / src.name)
                figs.append(f"![{f}](results/{name}/{src.name})")
        lines += [" ".join(figs), ""]
    doc.write_text("\n".join(lines) + "\n")
    return doc, gaps
