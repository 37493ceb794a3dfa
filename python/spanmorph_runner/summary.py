"""The numbers each run reports: altitude loss, errors, RPM excursion, trim and power tables."""

from __future__ import annotations

import numpy as np

from spanmorph_runner.cosim import RunResult
from spanmorph_runner.scenarios import Scenario
from spanmorph_runner.units import DEG_PER_RAD, FT_PER_M, HP_PER_W, KT_PER_MPS, RPM_PER_RADPS

# (key, vehicle output, factor to paper units, paper unit)
TRIM_ROWS = [
    ("theta0_deg", "rotor.theta0", DEG_PER_RAD),
    ("theta1s_deg", "rotor.theta1s", DEG_PER_RAD),
    ("theta1c_deg", "rotor.theta1c", DEG_PER_RAD),
    ("theta0TR_deg", "tailRotor.theta0", DEG_PER_RAD),
    ("phi_deg", "euler.phi", DEG_PER_RAD),
    ("theta_deg", "euler.theta", DEG_PER_RAD),
    ("beta0_deg", "rotor.beta0", DEG_PER_RAD),
    ("P_induced_hp", "rotor.power.induced", HP_PER_W),
    ("P_profile_hp", "rotor.power.profile", HP_PER_W),
    ("P_total_hp", "rotor.power.total", HP_PER_W),
    ("thrust_lbf", "rotor.thrust", 0.2248089430997105),
    ("torque_lbfft", "rotor.torque", 0.7375621492772654),
]


def trim_table(outputs: dict[str, float]) -> dict[str, float]:
    """Paper-unit trim row from vehicle outputs keyed by variable name (no component prefix)."""
    return {key: outputs[var] * k for key, var, k in TRIM_ROWS if var in outputs}


def summarise(run: RunResult, sc: Scenario) -> dict:
    t = run.time_s
    g = run.get
    h = g("vehicle.altitude")
    h0 = h[0]
    after = t >= sc.start_s
    if not after.any():  # the flight ended before the morph started: all of it
        after[:] = True
    i_min = int(np.argmin(np.where(after, h, np.inf)))
    vx, vy = g("vehicle.groundSpeed.longitudinal"), g("vehicle.groundSpeed.lateral")
    vz = g("vehicle.groundSpeed.vertical")
    psi = g("vehicle.euler.psi")
    omega = g("vehicle.rotor.omega")
    thrust = g("vehicle.rotor.thrust")
    # Pilot commands are zero increments: the commanded ground speeds and heading are the trim ones.
    dvx, dvy = np.abs(vx - vx[0]), np.abs(vy - vy[0])
    dpsi = np.abs(np.angle(np.exp(1j * (psi - psi[0]))))
    domega = omega - omega[0]
    end = {
        c.variable: float(run.values[-1, i])
        for i, c in enumerate(run.columns)
        if c.component == "vehicle"
    }
    start = {
        c.variable: float(run.values[0, i])
        for i, c in enumerate(run.columns)
        if c.component == "vehicle"
    }
    return {
        "scenario": sc.name,
        "description": sc.description,
        **status(run),
        "compensator": sc.compensator,
        "airspeed_kt": sc.airspeed_kt,
        "morph": sc.morph,
        "initial_radius_ft": sc.initial_radius_ft,
        "target_radius_ft": sc.target_radius_ft,
        "morph_start_s": sc.start_s,
        "morph_duration_s": sc.duration_s,
        "stop_s": float(t[-1]),
        "max_altitude_loss_ft": float((h0 - h[i_min]) * FT_PER_M),
        "max_altitude_loss_time_s": float(t[i_min]),
        "final_altitude_error_ft": float((h[-1] - h0) * FT_PER_M),
        "worst_ground_speed_error_kt": {
            "longitudinal": float(dvx.max() * KT_PER_MPS),
            "lateral": float(dvy.max() * KT_PER_MPS),
            "vertical_ft_per_min": float(np.abs(vz - vz[0]).max() * FT_PER_M * 60.0),
        },
        "worst_heading_error_deg": float(dpsi.max() * DEG_PER_RAD),
        "final_heading_error_deg": float(np.angle(np.exp(1j * (psi[-1] - psi[0]))) * DEG_PER_RAD),
        "rpm_excursion": {
            "max_rpm": float(domega.max() * RPM_PER_RADPS),
            "min_rpm": float(domega.min() * RPM_PER_RADPS),
            "max_abs_percent": float(np.abs(domega).max() / omega[0] * 100.0),
        },
        "thrust_over_initial": {
            "min": float(thrust.min() / thrust[0]),
            "max": float(thrust.max() / thrust[0]),
        },
        "trim_start": trim_table(start),
        "closed_loop_end": trim_table(end),
        **health(run),
        "fmu_log": [str(line) for line in run.log[:MAX_LOG_LINES]],
    }


# FMU messages kept in the summary (errors and warnings only are logged; a long list is a
# symptom, its start the cause).
MAX_LOG_LINES = 50


def status(run: RunResult) -> dict:
    """ "ok", or "failed" with why and when (a departure, or a component that refused a step)."""
    if run.stop is None:
        return {"status": "ok"}
    return {
        "status": "failed",
        "failure": {"cause": run.stop.cause, "time_s": run.stop.time_s, "reason": run.stop.reason},
    }


def health(run: RunResult) -> dict:
    """The controller's health outputs, where it has them: the first time it went bad, its code,
    and the controller's log message from then on (the reason it gives)."""
    names = run.index()
    if "controller.health.ok" not in names:
        return {}
    ok = run.get("controller.health.ok")
    bad = np.flatnonzero(ok < 0.5)
    if bad.size == 0:
        return {"health": {"ok": True}}
    k = int(bad[0])
    t_bad = float(run.time_s[k])
    out: dict = {"ok": False, "first_bad_time_s": t_bad}
    if "controller.health.code" in names:
        out["code"] = int(run.get("controller.health.code")[k])
    step = float(run.time_s[1] - run.time_s[0]) if run.time_s.size > 1 else 0.0
    said = [
        line.message
        for line in run.log
        if line.component == "controller" and line.time_s >= t_bad - step
    ]
    if said:
        out["reason"] = said[0]
    return {"health": out}


def table_lines(s: dict) -> list[str]:
    gs = s["worst_ground_speed_error_kt"]
    rpm = s["rpm_excursion"]
    rows = [
        (
            "max altitude loss",
            f"{s['max_altitude_loss_ft']:.2f} ft at t = {s['max_altitude_loss_time_s']:.1f} s",
        ),
        ("final altitude error", f"{s['final_altitude_error_ft']:+.2f} ft"),
        (
            "worst ground-speed error",
            f"long {gs['longitudinal']:.3f} kt, lat {gs['lateral']:.3f} kt, "
            f"vert {gs['vertical_ft_per_min']:.1f} ft/min",
        ),
        ("worst heading error", f"{s['worst_heading_error_deg']:.3f} deg"),
        (
            "RPM excursion",
            f"{rpm['min_rpm']:+.2f} / {rpm['max_rpm']:+.2f} rpm ({rpm['max_abs_percent']:.2f} %)",
        ),
        (
            "thrust / initial",
            f"{s['thrust_over_initial']['min']:.4f} .. {s['thrust_over_initial']['max']:.4f}",
        ),
    ]
    if s.get("status") == "failed":
        f = s["failure"]
        rows.insert(0, ("status", f"FAILED ({f['cause']}): {f['reason']}"))
    h = s.get("health")
    if h is not None:
        # A departure the controller had not flagged by the stop: its health covers the rows
        # flown, no more.
        ok = "ok" if s.get("status") != "failed" else f"ok up to the stop (t = {s['stop_s']:.2f} s)"
        rows.append(
            (
                "controller health",
                ok
                if h["ok"]
                else f"bad from t = {h['first_bad_time_s']:.2f} s"
                + (f", code {h['code']}" if "code" in h else "")
                + (f": {h['reason']}" if "reason" in h else ""),
            )
        )
    if s.get("trim_end_error"):
        rows.append(("end-radius trim", f"none: {s['trim_end_error']}"))
    w = max(len(r[0]) for r in rows)
    out = [f"{s['scenario']}: {s['description']}"]
    out += [f"  {k:<{w}}  {v}" for k, v in rows]
    if "trim_end" in s:
        keys = list(s["trim_start"])
        out.append(
            f"  {'trim':<14}"
            + "".join(f"{k:>16}" for k in ("trim start R", "trim end R", "closed-loop end"))
        )
        for k in keys:
            out.append(
                f"  {k:<14}{s['trim_start'][k]:>16.2f}{s['trim_end'].get(k, float('nan')):>16.2f}"
                f"{s['closed_loop_end'].get(k, float('nan')):>16.2f}"
            )
    return out
