"""Paper-style figures of one run (PNG, matplotlib Agg) and the cross-run comparisons."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from spanmorph_runner.cosim import RunResult  # noqa: E402
from spanmorph_runner.units import (  # noqa: E402
    DEG_PER_RAD,
    FPM_PER_MPS,
    FT_PER_M,
    KT_PER_MPS,
    LBF_PER_N,
    LBFFT_PER_NM,
    RPM_PER_RADPS,
)


def _panels(path: Path, t, panels, title: str) -> Path:
    """panels: [(ylabel, [(label, y, style)])]; one row each, shared time axis."""
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(7.0, 1.9 * len(panels) + 0.6))
    axes = [axes] if len(panels) == 1 else list(axes)
    for ax, (ylabel, curves) in zip(axes, panels, strict=True):
        for label, y, style in curves:
            ax.plot(t, y, style, label=label, linewidth=1.2)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
        if len(curves) > 1:
            ax.legend(fontsize=7, loc="best")
    axes[-1].set_xlabel("time, s")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def run_figures(run: RunResult, out: Path, title: str) -> list[Path]:
    g, t = run.get, run.time_s
    names = run.index()

    def opt(name):
        return g(name) if name in names else None

    def ref(name, k):
        y = opt(name)
        return [] if y is None else [("commanded", y * k, "--")]

    files = [
        _panels(
            out / "radius_thrust_torque.png",
            t,
            [
                ("R_span, ft", [("", g("vehicle.rotor.radiusActual") * FT_PER_M, "-")]),
                ("thrust, lbf", [("", g("vehicle.rotor.thrust") * LBF_PER_N, "-")]),
                ("torque, lbf·ft", [("", g("vehicle.rotor.torque") * LBFFT_PER_NM, "-")]),
            ],
            title,
        ),
        _panels(
            out / "controls.png",
            t,
            [
                ("θ0, deg", [("", g("vehicle.rotor.theta0") * DEG_PER_RAD, "-")]),
                ("θ1s, deg", [("", g("vehicle.rotor.theta1s") * DEG_PER_RAD, "-")]),
                ("θ1c, deg", [("", g("vehicle.rotor.theta1c") * DEG_PER_RAD, "-")]),
                ("θ0TR, deg", [("", g("vehicle.tailRotor.theta0") * DEG_PER_RAD, "-")]),
            ],
            title + ": collective, cyclic, tail-rotor collective",
        ),
        _panels(
            out / "attitudes.png",
            t,
            [
                (
                    "φ, deg",
                    [
                        ("actual", g("vehicle.euler.phi") * DEG_PER_RAD, "-"),
                        *ref("controller.reference.phi", DEG_PER_RAD),
                    ],
                ),
                (
                    "θ, deg",
                    [
                        ("actual", g("vehicle.euler.theta") * DEG_PER_RAD, "-"),
                        *ref("controller.reference.theta", DEG_PER_RAD),
                    ],
                ),
            ],
            title + ": attitudes",
        ),
        _panels(
            out / "flapping.png",
            t,
            [
                ("β0, deg", [("", g("vehicle.rotor.beta0") * DEG_PER_RAD, "-")]),
                ("β1s, deg", [("", g("vehicle.rotor.beta1s") * DEG_PER_RAD, "-")]),
                ("β1c, deg", [("", g("vehicle.rotor.beta1c") * DEG_PER_RAD, "-")]),
            ],
            title + ": coning and flapping",
        ),
        _panels(
            out / "ground_speeds.png",
            t,
            [
                (
                    "V_long, kt",
                    [
                        ("actual", g("vehicle.groundSpeed.longitudinal") * KT_PER_MPS, "-"),
                        *ref("controller.reference.groundSpeed.longitudinal", KT_PER_MPS),
                    ],
                ),
                (
                    "V_lat, kt",
                    [
                        ("actual", g("vehicle.groundSpeed.lateral") * KT_PER_MPS, "-"),
                        *ref("controller.reference.groundSpeed.lateral", KT_PER_MPS),
                    ],
                ),
                (
                    "V_vert, ft/min",
                    [
                        ("actual", g("vehicle.groundSpeed.vertical") * FPM_PER_MPS, "-"),
                        *ref("controller.reference.verticalSpeed", FPM_PER_MPS),
                    ],
                ),
                ("altitude, ft", [("", g("vehicle.altitude") * FT_PER_M, "-")]),
            ],
            title + ": ground speeds and altitude",
        ),
        _panels(
            out / "rpm.png",
            t,
            [
                ("Ω, rpm", [("", g("vehicle.rotor.omega") * RPM_PER_RADPS, "-")]),
            ],
            title + ": rotor speed",
        ),
    ]
    return files


def altitude_overlay(path: Path, runs: list[tuple[str, object, object]], title: str) -> Path:
    """runs: [(label, time_s, altitude_m)]: altitude change from the start, ft."""
    fig, ax = plt.subplots(figsize=(7.0, 3.2))
    for label, t, h in runs:
        ax.plot(t, (h - h[0]) * FT_PER_M, label=label, linewidth=1.2)
    ax.set_xlabel("time, s")
    ax.set_ylabel("altitude change, ft")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
