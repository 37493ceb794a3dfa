"""Root-locus style plot of the CSV written by `spanmorph robustness`.

Left: closed-loop poles (the nominal inversion model around the vehicle at each radius).
Middle: the same, zoomed on the low-frequency region. Right: the open-loop poles of the
reduced (8-state) vehicle model vs radius. One colour per radius.

    .venv/bin/python python/plots/eigenvalues.py results/robustness_eigenvalues.csv \
        --png results/robustness_eigenvalues.png
"""

from __future__ import annotations

import argparse
import csv
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path: Path) -> dict[str, dict[float, list[tuple[float, float]]]]:
    """{system: {radius_ft: [(re, im), ...]}}."""
    out: dict[str, dict[float, list[tuple[float, float]]]] = defaultdict(lambda: defaultdict(list))
    with path.open(newline="") as f:
        for row in csv.DictReader(f):
            out[row["system"]][float(row["radius_ft"])].append(
                (float(row["re_per_s"]), float(row["im_rad_per_s"]))
            )
    return out


def scatter(ax, by_radius: dict[float, list[tuple[float, float]]], colours: dict) -> None:
    for radius, poles in sorted(by_radius.items()):
        re = [p[0] for p in poles]
        im = [p[1] for p in poles]
        ax.scatter(re, im, s=18, marker="x", color=colours[radius], label=f"{radius:g} ft")
    ax.axvline(0.0, color="0.6", lw=0.8)
    ax.axhline(0.0, color="0.6", lw=0.8)
    ax.set_xlabel("real part, 1/s")
    ax.set_ylabel("imaginary part, rad/s")
    ax.grid(True, lw=0.3)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("csv", type=Path)
    p.add_argument("--png", type=Path, required=True)
    p.add_argument("--zoom", type=float, default=1.2, help="half-width of the zoomed region, 1/s")
    a = p.parse_args(argv)

    data = read(a.csv)
    radii = sorted(data["closed"])
    cmap = plt.get_cmap("viridis")
    colours = {r: cmap(k / max(len(radii) - 1, 1)) for k, r in enumerate(radii)}

    fig, axes = plt.subplots(1, 3, figsize=(16, 5.2))
    scatter(axes[0], data["closed"], colours)
    axes[0].set_title("closed loop, inversion model at the nominal radius")
    scatter(axes[1], data["closed"], colours)
    axes[1].set_xlim(-a.zoom, 0.1 * a.zoom)
    axes[1].set_ylim(-a.zoom, a.zoom)
    axes[1].set_title("closed loop, low-frequency region")
    scatter(axes[2], data["open_reduced"], colours)
    axes[2].set_title("open loop, reduced vehicle model")
    axes[0].legend(title="R_span", fontsize=8)
    fig.tight_layout()
    a.png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(a.png, dpi=120)
    print(f"wrote {a.png}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
