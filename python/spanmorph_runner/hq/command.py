"""`python -m spanmorph_runner hq --airspeed-kt KT --radius-ft FT --loop closed|open --out DIR`:
fly the four sweeps (and the heave step) of one case, identify the frequency responses, compare
them with the linear model, compute the ADS-33E-PRF metrics and write `DIR/hq.json`,
`DIR/bode.png` and `DIR/ads33e.png`.

`hq.json`: the case, the method (sweep, window, coherence limits, stabilising loop), and per axis
(`roll`, `pitch`, `yaw`, `heave`) `bandwidth_rad_s`, `phase_delay_s`, `level`, `level_note`,
`fit` (largest magnitude and phase error against the linear model over 0.4-10 rad/s where the
coherence is at least 0.8), the same metrics of the linear model under `linear`, and for heave
the height-response fit (`time_constant_s`, `time_delay_s`, identified and linear)."""

from __future__ import annotations

import argparse
import json
import math
import sys
import tempfile
from pathlib import Path

import numpy as np

from spanmorph_runner import staging
from spanmorph_runner.arguments import finite_float
from spanmorph_runner.hq import boundaries, flights
from spanmorph_runner.lazy import lazy_import
from spanmorph_runner.ssp import SspError, read_ssp

# scipy: only when the command runs.
sps = lazy_import("scipy.signal")
ads33 = lazy_import("spanmorph_runner.hq.ads33")
linear = lazy_import("spanmorph_runner.hq.linear")
spectral = lazy_import("spanmorph_runner.hq.spectral")

RADIUS_RANGE_FT = (22.8, 31.5)
DEFAULT_SWEEP = flights.Sweep()
WINDOW_S = 20.0
METRIC_COHERENCE = 0.6
OMEGA_MAX_RAD_S = 25.0
LINEAR_GRID = np.logspace(math.log10(0.05), math.log10(50.0), 300)
HEAVE_STEP = {"open": 1.0, "closed": 0.3}  # % collective, m/s command
HEAVE_LEAD_S, HEAVE_STOP_S = 15.0, 23.0
RESPONSE_TYPE = {
    "closed": {"roll": "attitude", "pitch": "attitude", "yaw": "rate"},
    "open": {"roll": "rate", "pitch": "rate", "yaw": "rate"},
}


class HqError(RuntimeError):
    """A case that cannot be run as asked."""


def check_arguments(airspeed_kt, radius_ft, loop) -> None:
    if airspeed_kt is None or radius_ft is None or loop is None:
        raise HqError("hq needs --airspeed-kt, --radius-ft and --loop closed|open")
    if not (math.isfinite(airspeed_kt) and airspeed_kt >= 0.0):
        raise HqError(f"--airspeed-kt {airspeed_kt}: must be a finite number >= 0")
    lo, hi = RADIUS_RANGE_FT
    if not (math.isfinite(radius_ft) and lo <= radius_ft <= hi):
        raise HqError(f"--radius-ft {radius_ft}: must lie in the morphing range {lo}-{hi} ft")
    if loop not in ("closed", "open"):
        raise HqError(f"--loop {loop!r}: closed or open")


# --- flights -------------------------------------------------------------------------------


def _sweep_flights(system, work, airspeed_kt, radius_ft, loop_kind, sweep, stab):
    t = np.arange(round(sweep.stop_s / flights.STEP_S) + 1) * flights.STEP_S
    records = {}
    for i, axis in enumerate(flights.AXES):
        if loop_kind == "closed":
            cmd = sweep.signal(t, flights.CLOSED_AMPLITUDE[axis])
            records[axis] = flights.fly_closed(
                system, work, airspeed_kt, radius_ft, axis, cmd, sweep.stop_s
            )
        else:
            u = np.zeros((4, t.size))
            u[i] = sweep.signal(t, flights.OPEN_AMPLITUDE_PCT)
            records[axis] = flights.fly_open(
                system, work, airspeed_kt, radius_ft, u, stab, sweep.stop_s
            )
    return records


def _heave_step_flight(system, work, airspeed_kt, radius_ft, loop_kind, stab):
    """The climb-rate response to a step, per unit step: the flight with the step minus the same
    flight without it (a case off the controller's nominal radius starts with a slow transient,
    and the bare airframe drifts; both cancel in the difference)."""
    t = np.arange(round(HEAVE_STOP_S / flights.STEP_S) + 1) * flights.STEP_S
    step = np.where(t >= HEAVE_LEAD_S, HEAVE_STEP[loop_kind], 0.0)
    vz = []
    for s in (step, np.zeros_like(step)):
        if loop_kind == "closed":
            rec = flights.fly_closed(system, work, airspeed_kt, radius_ft, "heave", s, HEAVE_STOP_S)
        else:
            u = np.zeros((4, t.size))
            u[3] = s
            held = stab.without_heave()
            rec = flights.fly_open(system, work, airspeed_kt, radius_ft, u, held, HEAVE_STOP_S)
        vz.append(rec.outputs["groundSpeed.vertical"])
    return t - HEAVE_LEAD_S, (vz[0] - vz[1]) / HEAVE_STEP[loop_kind]


# --- identification ------------------------------------------------------------------------


def _identified(records, loop_kind) -> dict[str, spectral.FrequencyResponse]:
    out = {}
    for i, axis in enumerate(flights.AXES):
        y_name = flights.OUTPUTS[i]
        if loop_kind == "closed":
            rec = records[axis]
            u = rec.inputs[flights.CLOSED_COMMAND[axis]]
            recs = [(u[None, :], rec.outputs[y_name])]
            fr = spectral.frequency_response(recs, flights.STEP_S, WINDOW_S)
        else:
            recs = [
                (
                    np.vstack([records[a].inputs[s] for s in flights.STICKS]),
                    records[a].outputs[y_name],
                )
                for a in flights.AXES
            ]
            fr = spectral.frequency_response(recs, flights.STEP_S, WINDOW_S, input_index=i)
        keep = fr.omega_rad_s <= OMEGA_MAX_RAD_S
        out[axis] = spectral.FrequencyResponse(fr.omega_rad_s[keep], fr.h[keep], fr.coherence[keep])
    return out


def _linear_response(models, loop_kind, axis, omega) -> np.ndarray:
    out = linear.ATTITUDE[axis]
    if loop_kind == "open":
        return models["open"].response("controls", linear.STICK[axis], out, omega)
    model = models["free"] if axis == "yaw" else models["held"]
    return model.response("commands", linear.COMMAND[axis], out, omega)


def _linear_heave_step(models, loop_kind, stab) -> tuple[np.ndarray, np.ndarray]:
    t = np.arange(0.0, HEAVE_STOP_S - HEAVE_LEAD_S + 1e-9, flights.STEP_S)
    if loop_kind == "open":
        m = models["open"]
        a = linear.with_stabilising_loop(m, stab.without_heave().k)
        names, b, d = m.groups["controls"]
        col = names.index("coll")
    else:
        m = models["held"]
        a = m.a
        names, b, d = m.groups["commands"]
        col = names.index("command.verticalSpeed")
    k = m.outputs.index("v_z_up")
    sys_ = sps.StateSpace(a, b[:, [col]], m.c[[k]], d[[k]][:, [col]])
    _, y, _ = sps.lsim(sys_, np.ones_like(t), t)
    return t, np.asarray(y).ravel()


# --- metrics -------------------------------------------------------------------------------


def _clean(x):
    if isinstance(x, dict):
        return {k: _clean(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_clean(v) for v in x]
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, np.floating):
        return _clean(float(x))
    return x


def _axis_result(axis, loop_kind, fr, h_lin, lin_grid_h) -> dict:
    fit = ads33.fit_error(fr.omega_rad_s, fr.h, fr.coherence, h_lin)
    low = -90.0 if RESPONSE_TYPE[loop_kind].get(axis) == "rate" else 0.0
    # Heave has no integrator: its phase is referenced at the lowest frequency (the linear grid's;
    # the identified curve the same branch as the linear one there).
    ref = LINEAR_GRID[0] if axis == "heave" else ads33.REFERENCE_OMEGA_RAD_S
    ph_lin = ads33.normalised_phase_deg(LINEAR_GRID, lin_grid_h, low, ref)
    ph_id = ads33.normalised_phase_deg(fr.omega_rad_s, fr.h, low)
    near = np.interp(np.log(fr.omega_rad_s), np.log(LINEAR_GRID), ph_lin)
    ph_id = ph_id - 180.0 * np.round((ph_id - near) / 180.0)
    curves = {
        "identified_response": {
            "omega_rad_s": fr.omega_rad_s.tolist(),
            "magnitude_db": (20 * np.log10(np.abs(fr.h))).tolist(),
            "phase_deg": ph_id.tolist(),
            "coherence": fr.coherence.tolist(),
        },
        "linear_response": {
            "omega_rad_s": LINEAR_GRID.tolist(),
            "magnitude_db": (20 * np.log10(np.abs(lin_grid_h))).tolist(),
            "phase_deg": ph_lin.tolist(),
        },
    }
    if axis == "heave":
        return {"fit": fit, **curves}
    return {"fit": fit, **bandwidth_result(axis, loop_kind, curves)}


def _response(curve: dict) -> tuple[np.ndarray, np.ndarray]:
    w = np.asarray(curve["omega_rad_s"])
    h = 10.0 ** (np.asarray(curve["magnitude_db"]) / 20.0) * np.exp(
        1j * np.radians(curve["phase_deg"])
    )
    return w, h


def bandwidth_result(axis: str, loop_kind: str, curves: dict) -> dict:
    """The bandwidth metrics and level of an axis from its stored responses (`hq.json`'s
    `identified_response`, `linear_response`), identified and linear over the same range: the
    identified points with coherence >= METRIC_COHERENCE, the linear response between the first
    and last of them (below, the bare airframe's slow modes turn the phase through -135 deg as
    well, a crossing the sweep does not resolve)."""
    rtype = RESPONSE_TYPE[loop_kind][axis]
    w, h = _response(curves["identified_response"])
    good = np.asarray(curves["identified_response"]["coherence"]) >= METRIC_COHERENCE
    wl, hl = _response(curves["linear_response"])
    if good.sum() >= 3:
        ident = ads33.bandwidth_metrics(w[good], h[good], rtype)
        lo, hi = w[good][0], w[good][-1]
        inside = (wl >= lo) & (wl <= hi)
        lin = ads33.bandwidth_metrics(wl[inside], hl[inside], rtype)
        rng = [float(lo), float(hi)]
    else:
        ident = {"bandwidth_rad_s": None, "phase_delay_s": None}
        lin = ads33.bandwidth_metrics(wl, hl, rtype)
        rng = None
    level, note = boundaries.bandwidth_level(axis, ident.get("bandwidth_rad_s"))
    return {
        **ident,
        "level": level,
        "level_note": note,
        "metric_coherence": METRIC_COHERENCE,
        "metric_range_rad_s": rng,
        "linear": lin,
        **curves,
    }


def recompute_metrics(result: dict) -> dict:
    """`result` (a `hq.json`) with the bandwidth metrics and levels computed anew from its stored
    responses by `bandwidth_result`, as `run` computes them (for results written before a change
    of the metric rules; the flights and spectra are not redone)."""
    loop_kind = result["case"]["loop"]
    for axis in ("roll", "pitch", "yaw"):
        v = result["axes"][axis]
        curves = {k: v[k] for k in ("identified_response", "linear_response")}
        result["axes"][axis] = _clean(
            {"fit": v["fit"], **bandwidth_result(axis, loop_kind, curves)}
        )
    return result


def _heave_result(ident_step, lin_step, fit) -> dict:
    ident = ads33.height_response_fit(*ident_step)
    lin = ads33.height_response_fit(*lin_step)
    level, source = boundaries.height_response_level(
        ident["time_constant_s"], ident["time_delay_s"]
    )
    return {
        "bandwidth_rad_s": None,
        "phase_delay_s": None,
        "time_constant_s": ident["time_constant_s"],
        "time_delay_s": ident["time_delay_s"],
        "height_response_fit": ident,
        "level": level,
        "level_note": f"height-response criterion; {source}",
        "fit": fit,
        "linear": {"height_response_fit": lin},
    }


# --- the command ---------------------------------------------------------------------------


def run(
    airspeed_kt: float,
    radius_ft: float,
    loop_kind: str,
    out_dir: Path,
    ssp: Path,
    cli: Path,
    sweep: flights.Sweep = DEFAULT_SWEEP,
    make_figures: bool = True,
) -> dict:
    check_arguments(airspeed_kt, radius_ft, loop_kind)
    system = read_ssp(ssp)
    out_dir.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=out_dir, prefix=".hq-") as tmp:
        work = Path(tmp)
        models = _linear_models(system, work, cli, airspeed_kt, radius_ft, loop_kind)
        stab = _stabilising_loop(models, loop_kind)
        records = _sweep_flights(system, work, airspeed_kt, radius_ft, loop_kind, sweep, stab)
        ident_step = _heave_step_flight(system, work, airspeed_kt, radius_ft, loop_kind, stab)
    identified = _identified(records, loop_kind)
    result_axes, bode = {}, {}
    for axis in flights.AXES:
        fr = identified[axis]
        h_lin = _linear_response(models, loop_kind, axis, fr.omega_rad_s)
        grid_h = _linear_response(models, loop_kind, axis, LINEAR_GRID)
        result_axes[axis] = _axis_result(axis, loop_kind, fr, h_lin, grid_h)
        bode[axis] = (fr, grid_h)
    lin_step = _linear_heave_step(models, loop_kind, stab)
    heave_curves = {k: v for k, v in result_axes["heave"].items() if k != "fit"}
    result_axes["heave"] = {
        **_heave_result(ident_step, lin_step, result_axes["heave"]["fit"]),
        **heave_curves,
    }
    result = _clean(
        {
            "case": {"airspeed_kt": airspeed_kt, "radius_ft": radius_ft, "loop": loop_kind},
            "method": _method(loop_kind, sweep, stab),
            "axes": result_axes,
        }
    )
    if make_figures:
        from spanmorph_runner.hq import figures

        cond = "hover" if airspeed_kt == 0 else f"{airspeed_kt:g} kt"
        title = f"{cond}, {radius_ft:g} ft, {loop_kind} loop"
        figures.bode(bode, LINEAR_GRID, loop_kind, title, out_dir / "bode.png")
        figures.chart([result], out_dir / "ads33e.png", title)
        figures.height_step(ident_step, lin_step, title, out_dir / "height_response.png")
    # Last and whole (renamed into place): a hq.json is a complete case.
    part = out_dir / "hq.json.part"
    part.write_text(json.dumps(result, indent=2) + "\n")
    part.replace(out_dir / "hq.json")
    return result


def _linear_models(system, work, cli, airspeed_kt, radius_ft, loop_kind) -> dict:
    work.mkdir(parents=True, exist_ok=True)
    full, reduced = linear.bare_airframe(cli, airspeed_kt, radius_ft)
    models = {"open": full, "reduced": reduced}
    if loop_kind == "closed":
        set_name = flights.base_set(system, airspeed_kt)
        choice = system.parameter_sets[set_name].get("controller", {}).get("model.inversion", 1)
        paths = system.extract_fmus(work / "fmus")
        inv = linear.controller_inversion(paths["controller"], int(choice), work)
        models["held"] = linear.closed_loop(cli, airspeed_kt, radius_ft, inv, heading_hold=True)
        models["free"] = linear.closed_loop(cli, airspeed_kt, radius_ft, inv, heading_hold=False)
    return models


def _stabilising_loop(models, loop_kind) -> flights.StabilisingLoop:
    stab = flights.StabilisingLoop(linear.stabilising_gains(models["reduced"]))
    if loop_kind == "open":
        worst = linear.slowest_pole(linear.with_stabilising_loop(models["open"], stab.k))
        if worst >= 0.0:
            raise HqError(
                f"the stabilising loop leaves the linear bare airframe unstable "
                f"(largest real part {worst:.3f} 1/s): no sweep flown"
            )
        stab.slowest_pole_per_s = worst
    return stab


def _method(loop_kind, sweep, stab) -> dict:
    m = {
        "sweep": {
            "shape": "logarithmic (inputs.log_sweep)",
            "omega_rad_s": [sweep.omega_start_rad_s, sweep.omega_end_rad_s],
            "duration_s": sweep.duration_s,
            "record_s": sweep.stop_s,
            "step_s": flights.STEP_S,
        },
        "spectral": {
            "window_s": WINDOW_S,
            "overlap": 0.8,
            "estimate": "Hann-windowed cross/auto spectra (scipy.signal.csd)",
        },
        "fit_band_rad_s": list(ads33.FIT_BAND_RAD_S),
        "fit_coherence": ads33.FIT_COHERENCE,
        "metric_coherence": METRIC_COHERENCE,
        "mte": boundaries.MTE,
    }
    if loop_kind == "closed":
        m["inputs"] = {a: flights.CLOSED_COMMAND[a] for a in flights.AXES}
        m["amplitudes"] = {a: flights.CLOSED_AMPLITUDE[a] for a in flights.AXES}
        m["linear_model"] = "spanmorph command-response (full plant, FMU's inversion model)"
    else:
        m["inputs"] = dict(zip(flights.AXES, flights.STICKS, strict=True))
        m["amplitude_pct"] = flights.OPEN_AMPLITUDE_PCT
        m["linear_model"] = "spanmorph linearize (full model)"
        m["identification"] = "four-input solve over the four sweeps (sticks as applied)"
        m["stabilising_loop"] = {
            "law": "sticks = trim + sweep - K (x - x_trim), LQR of the reduced model",
            "states": list(linear.LQR_STATES),
            "q_weights": list(linear.LQR_Q),
            "k_pct_per_si": stab.k.tolist(),
            "slowest_linear_pole_per_s": stab.slowest_pole_per_s,
        }
    m["heave_step"] = {"size": HEAVE_STEP[loop_kind], "fit_s": ads33.HEIGHT_FIT_S}
    return m


def add_parser(sub, root: Path) -> None:
    """Registers `hq` on the runner's subcommands."""
    h = sub.add_parser(
        "hq", help="frequency sweeps, ADS-33E bandwidth and phase delay -> DIR/hq.json"
    )
    h.add_argument("--airspeed-kt", type=finite_float)
    h.add_argument("--radius-ft", type=finite_float)
    h.add_argument("--loop", help="closed (the three FMUs, outer loop off) or open (bare airframe)")
    h.add_argument("--cli", type=Path, default=root / "target" / "release" / "spanmorph")
    h.add_argument(
        "--sweep-s",
        type=finite_float,
        default=flights.Sweep().duration_s,
        help="duration of each sweep, s (default: %(default)s)",
    )
    h.add_argument("--no-figures", action="store_true")
    h.set_defaults(func=_cmd_hq)


def _cmd_hq(a: argparse.Namespace) -> int:
    try:
        check_arguments(a.airspeed_kt, a.radius_ft, a.loop)
        if not (math.isfinite(a.sweep_s) and a.sweep_s >= 2 * WINDOW_S):
            raise HqError(f"--sweep-s {a.sweep_s}: at least {2 * WINDOW_S:g} s (two windows)")
        sweep = flights.Sweep(duration_s=a.sweep_s)
        staging.writable_dir(a.out)
        r = run(a.airspeed_kt, a.radius_ft, a.loop, a.out, a.ssp, a.cli, sweep, not a.no_figures)
    except (HqError, flights.FlightError, linear.LinearError, SspError, ValueError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2 if isinstance(e, HqError) else 1
    for axis, v in r["axes"].items():
        bw, tp = v.get("bandwidth_rad_s"), v.get("phase_delay_s")
        f = v["fit"]
        print(
            f"{axis:<6} bandwidth {_fmt(bw)} rad/s, phase delay {_fmt(tp)} s, level {v['level']}, "
            f"fit {_fmt(f['max_magnitude_error_db'])} dB / {_fmt(f['max_phase_error_deg'])} deg"
        )
    print(f"wrote {a.out / 'hq.json'}")
    return 0


def _fmt(x) -> str:
    return "-" if x is None else f"{x:.3f}"
