"""The stall edge of the retracted rotor (docs/controller.md, "The stall edge"): the level-flight
trim's collective against airspeed from `spanmorph sweep --csv` files, and closed-loop flights
from the runner's `signals.parquet`: the thrust coefficient against the blade collective (the peak
and what lies past it), altitude and collective, power and rotor speed against time.

The figure of docs/figures/stall_edge_60kt.png (`spanmorph` is
`cargo run --release -p spanmorph-cli --`, the runner `PYTHONPATH=python .venv/bin/python -m
spanmorph_runner`):

    spanmorph sweep --airspeed 20:80:5 --radius-ft 22.8 --gross-weight-lb 20000 --csv s20.csv
    spanmorph sweep --airspeed 20:80:5 --radius-ft 22.8 --gross-weight-lb 18300 --csv s18.csv
    spanmorph sweep --airspeed 20:80:5 --radius-ft 26.8 --gross-weight-lb 20000 --csv b20.csv
    runner --out R run examples/stall-edge-60kt --name a
    runner --out R run examples/stall-edge-60kt --morph-duration-s 60 --name b
    runner --out R run examples/stall-edge-60kt --gross-weight-lb 18300 --name c
    .venv/bin/python python/plots/stall_edge.py --png docs/figures/stall_edge_60kt.png \\
        --sweep "22.8 ft, 20,000 lb=s20.csv" --sweep "22.8 ft, 18,300 lb=s18.csv" \\
        --sweep "26.8 ft, 20,000 lb=b20.csv" \\
        --flight "20,000 lb, 30 s=R/a/signals.parquet" --morph-end 60 \\
        --flight "20,000 lb, 60 s=R/b/signals.parquet" --morph-end 90 \\
        --flight "18,300 lb, 30 s=R/c/signals.parquet" --morph-end 60
"""

from __future__ import annotations

import argparse
import math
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
    HP_PER_W,
    KT_PER_MPS,
)

SWEEP_STYLES = ("o-", "s-", "^-", "v-")
FULL_THROTTLE_HP = 3624.0  # the engines at full throttle at 27 rad/s, 200 ft ISA (the trim's)


def labelled(text: str) -> tuple[str, Path]:
    label, sep, path = text.rpartition("=")
    if not sep:
        raise argparse.ArgumentTypeError(f"{text!r}: LABEL=FILE")
    return label, Path(path)


def read_flight(path: Path) -> dict[str, np.ndarray]:
    """A flight's signals.parquet (or signals.csv) as columns by name."""
    df = pl.read_parquet(path) if path.suffix == ".parquet" else pl.read_csv(path)
    return {c.split(" [")[0]: df[c].to_numpy() for c in df.columns}


def revolution_mean(x: np.ndarray, time_s: np.ndarray, omega: float) -> np.ndarray:
    """Centred mean over one revolution (the 4/rev blade passage out); NaN within half a
    revolution of either end."""
    n = max(1, round(2.0 * math.pi / omega / (time_s[1] - time_s[0])))
    out = np.full(x.shape, np.nan)
    out[n // 2 : n // 2 + x.size - n + 1] = np.convolve(x, np.full(n, 1.0 / n), mode="valid")
    return out


def plot(sweeps, flights, morph_end_s: dict[str, float], png: Path) -> None:
    fig, ax = plt.subplots(2, 2, figsize=(12, 8.5))
    a = ax[0, 0]
    for k, (label, path) in enumerate(sweeps):
        s = pl.read_csv(path)
        ok, no = s.filter(pl.col("converged")), s.filter(~pl.col("converged"))
        a.plot(
            ok["airspeed_m_per_s"] * KT_PER_MPS,
            ok["collective_pct"],
            SWEEP_STYLES[k % len(SWEEP_STYLES)],
            color=str(0.55 * k / max(1, len(sweeps) - 1)),  # greys: the flights have the colours
            label=label,
        )
        if no.height:
            a.plot(
                no["airspeed_m_per_s"] * KT_PER_MPS,
                no["collective_pct"],
                "rx",
                label="no trim: collective at its stop" if k == 0 else None,
            )
    a.axvline(60.0, color="grey", lw=0.8, ls=":")
    a.set(xlabel="airspeed, kt", ylabel="trim collective, %", title="level-flight trim")
    a.legend(fontsize=8)
    a.grid(alpha=0.3)

    rpm = ax[1, 1].twinx()
    for label, path in flights:
        f = read_flight(path)
        t = f["time"]
        om = float(f["vehicle.rotor.omega"][0])
        ct = revolution_mean(f["vehicle.rotor.ct"], t, om)
        th0 = revolution_mean(f["vehicle.rotor.theta0"], t, om) * DEG_PER_RAD
        # At the end radius only: during the morph C_T also grows as 1 / R^4.
        after = t >= morph_end_s.get(label, 0.0)
        i = np.nanargmax(np.where(after, ct, np.nan))
        (line,) = ax[0, 1].plot(th0[after], ct[after], lw=1.2, label=label)
        ax[0, 1].plot(th0[i], ct[i], "o", color=line.get_color())
        c = line.get_color()
        tr = t - morph_end_s.get(label, 0.0)
        h = (f["vehicle.altitude"] - f["vehicle.altitude"][0]) * FT_PER_M
        ax[1, 0].plot(tr, h, color=c, label=f"{label}: altitude")
        ax[1, 0].plot(tr, f["controller.stick.collective"], color=c, ls="--", lw=1.0)
        load = f["vehicle.drivetrain.loadTorque"] * f["vehicle.rotor.omega"] * HP_PER_W
        ax[1, 1].plot(tr, revolution_mean(load, t, om), color=c, label=f"{label}: drive train")
        ax[1, 1].plot(tr, f["vehicle.engine.power"] * HP_PER_W, color=c, ls="--", lw=1.0)
        rpm.plot(tr, 100.0 * (f["vehicle.rotor.omega"] / om - 1.0), color=c, ls=":", lw=1.2)
    a = ax[0, 1]
    a.set(
        xlabel="blade collective theta0 (revolution mean), deg",
        ylabel="thrust coefficient C_T (revolution mean)",
        title="after the morph (22.8 ft): C_T against collective (dot: peak)",
    )
    a.legend(fontsize=8)
    a.grid(alpha=0.3)
    a = ax[1, 0]
    a.set(
        xlabel="time from the end of the morph, s",
        ylabel="altitude change, ft (solid) / collective stick, % (dashed)",
        ylim=(-100, 105),
        title="altitude and collective",
    )
    a.legend(fontsize=8)
    a.grid(alpha=0.3)
    a = ax[1, 1]
    a.axhline(FULL_THROTTLE_HP, color="k", lw=0.8)
    a.annotate(
        "engines at full throttle (27 rad/s)",
        (0.02, FULL_THROTTLE_HP),
        xycoords=("axes fraction", "data"),
        va="bottom",
        fontsize=8,
    )
    a.set(
        xlabel="time from the end of the morph, s",
        ylabel="power, hp: drive train (solid), engines (dashed)",
        title="power and rotor speed (dotted, right)",
    )
    rpm.set_ylabel("rotor speed change, %")
    rpm.set_ylim(-12, 2)
    a.legend(fontsize=8, loc="center left")
    a.grid(alpha=0.3)
    for a in ax[1]:
        a.set_xlim(-40, 12)
    fig.suptitle("60 kt, rotor retracted 26.8 -> 22.8 ft: the stall edge at 20,000 lb")
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--png", type=Path, required=True)
    p.add_argument("--sweep", type=labelled, action="append", default=[], help="LABEL=CSV")
    p.add_argument("--flight", type=labelled, action="append", default=[], help="LABEL=CSV")
    p.add_argument(
        "--morph-end",
        type=float,
        action="append",
        default=[],
        help="per --flight, in order: the time its morph ends, s (time axis origin)",
    )
    a = p.parse_args(argv)
    if not a.flight:
        p.error("at least one --flight")
    ends = {label: t for (label, _), t in zip(a.flight, a.morph_end, strict=False)}
    try:
        plot(a.sweep, a.flight, ends, a.png)
    except (OSError, KeyError, ValueError, pl.exceptions.PolarsError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 1
    print(f"wrote {a.png}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
