"""The sliding section's terms in flight (crates/uh60/docs/morphing_blade.md, "The sliding
section in motion"): the same scenarios flown by two builds of the FMUs, the yaw rate, heading and
pedal before and after, and a table of the flights' yaw, pedal, rotor speed, altitude and ground
speed figures.

The figure of docs/figures/sliding_terms_30s.png (the runner is `PYTHONPATH=python
.venv/bin/python -m spanmorph_runner`, each build's own checkout and `dist/`):

    runner --out B run cruise40-extend-30s-pii cruise40-retract-30s-pii   # the build before
    runner --out A run cruise40-extend-30s-pii cruise40-retract-30s-pii   # the build after
    .venv/bin/python python/plots/sliding_terms.py --before B --after A \\
        --png docs/figures/sliding_terms_30s.png \\
        cruise40-extend-30s-pii cruise40-retract-30s-pii

`--table` prints the table of every scenario named (Markdown) instead of, or with, the figure.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import polars as pl  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from spanmorph_runner.units import (  # noqa: E402
    DEG_PER_RAD,
    FT_PER_M,
    KT_PER_MPS,
    RPM_PER_RADPS,
)

SIGNALS = {
    "t": "time",
    "psi": "vehicle.euler.psi",
    "r": "vehicle.body.r",
    "pedal": "controller.pedal",
    "omega": "vehicle.rotor.omega",
    "h": "vehicle.altitude",
    "vx": "vehicle.groundSpeed.longitudinal",
    "vy": "vehicle.groundSpeed.lateral",
}


def load(folder: Path, scenario: str) -> dict[str, np.ndarray]:
    """The signals of one flight, by the short names of SIGNALS (SI units)."""
    df = pl.read_parquet(folder / scenario / "signals.parquet")
    by_variable = {c.split(" [")[0]: c for c in df.columns}
    out = {}
    for key, name in SIGNALS.items():
        if name not in by_variable:
            raise SystemExit(f"error: {folder / scenario} has no signal {name}")
        out[key] = df[by_variable[name]].to_numpy()
    return out


def figures_of(d: dict[str, np.ndarray]) -> dict[str, float]:
    """Worst heading error and yaw rate, pedal excursion, rotor speed excursion, altitude loss and
    ground speed errors, each from the values at t = 0 (the trim: pilot commands are zero)."""
    dpsi = np.angle(np.exp(1j * (d["psi"] - d["psi"][0])))
    pedal = d["pedal"] - d["pedal"][0]
    domega = d["omega"] - d["omega"][0]
    return {
        "heading_deg": float(np.abs(dpsi).max() * DEG_PER_RAD),
        "yaw_rate_deg_s": float(np.abs(d["r"]).max() * DEG_PER_RAD),
        "pedal_pct": float(pedal[np.argmax(np.abs(pedal))]),
        "rpm": float(domega[np.argmax(np.abs(domega))] * RPM_PER_RADPS),
        "alt_loss_ft": float((d["h"][0] - d["h"].min()) * FT_PER_M),
        "v_long_kt": float(np.abs(d["vx"] - d["vx"][0]).max() * KT_PER_MPS),
        "v_lat_kt": float(np.abs(d["vy"] - d["vy"][0]).max() * KT_PER_MPS),
    }


COLUMNS = [
    ("heading_deg", "max heading error, deg", "{:.3f}"),
    ("yaw_rate_deg_s", "max yaw rate, deg/s", "{:.3f}"),
    ("pedal_pct", "pedal excursion, %", "{:+.3f}"),
    ("rpm", "rotor speed excursion, rpm", "{:+.2f}"),
    ("alt_loss_ft", "altitude loss, ft", "{:.2f}"),
    ("v_long_kt", "V_long error, kt", "{:.3f}"),
    ("v_lat_kt", "V_lat error, kt", "{:.3f}"),
]


def table(before: Path, after: Path, scenarios: list[str]) -> str:
    """Markdown: one row per scenario, each cell `before -> after`."""
    lines = [
        "| scenario | " + " | ".join(label for _, label, _ in COLUMNS) + " |",
        "|---" * (len(COLUMNS) + 1) + "|",
    ]
    for name in scenarios:
        b, a = figures_of(load(before, name)), figures_of(load(after, name))
        cells = [f"{fmt.format(b[k])} -> {fmt.format(a[k])}" for k, _, fmt in COLUMNS]
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def figure(before: Path, after: Path, scenarios: list[str], png: Path) -> None:
    """Yaw rate, heading change and pedal against time, before and after, one column each."""
    rows = [
        ("yaw rate r, deg/s", lambda d: d["r"] * DEG_PER_RAD),
        (
            "heading change, deg",
            lambda d: np.angle(np.exp(1j * (d["psi"] - d["psi"][0]))) * DEG_PER_RAD,
        ),
        ("pedal change, %", lambda d: d["pedal"] - d["pedal"][0]),
    ]
    fig, axes = plt.subplots(
        len(rows), len(scenarios), figsize=(5.2 * len(scenarios), 7.5), sharex=True, squeeze=False
    )
    for j, name in enumerate(scenarios):
        b, a = load(before, name), load(after, name)
        for i, (label, f) in enumerate(rows):
            ax = axes[i][j]
            ax.plot(b["t"], f(b), "--", color="0.45", lw=1.2, label="before: fixed-span kinematics")
            ax.plot(a["t"], f(a), "-", color="C0", lw=1.2, label="after: sliding-section terms")
            ax.grid(alpha=0.3)
            if j == 0:
                ax.set_ylabel(label)
            if i == 0:
                ax.set_title(name)
        axes[-1][j].set_xlabel("time, s")
    axes[0][0].legend(loc="best", fontsize=8)
    fig.suptitle("The sliding section's Coriolis torque on the airframe: 30 s morphs at 40 kt")
    fig.tight_layout()
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("scenarios", nargs="+", help="scenario names (result folders)")
    p.add_argument("--before", type=Path, required=True, help="results of the build before")
    p.add_argument("--after", type=Path, required=True, help="results of the build after")
    p.add_argument("--png", type=Path, help="write the figure here")
    p.add_argument("--table", action="store_true", help="print the Markdown table")
    args = p.parse_args(argv)
    if args.png is None and not args.table:
        p.error("nothing to do: give --png and/or --table")
    if args.png is not None:
        figure(args.before, args.after, args.scenarios, args.png)
    if args.table:
        print(table(args.before, args.after, args.scenarios))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
