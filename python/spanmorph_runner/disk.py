"""The run's rotor-disk figure: `spanmorph disk` at the run's airspeed and its start and end
radius, drawn by `python/plots/disk.py` (one PNG, both radii side by side)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
CLI = ROOT / "target" / "release" / "spanmorph"
PLOT = ROOT / "python" / "plots" / "disk.py"


class DiskError(RuntimeError):
    """The disk command or the plot failed, or the command is missing."""


def _run(cmd: list[str]) -> None:
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    if proc.returncode != 0:
        raise DiskError(f"{' '.join(cmd[:2])}: {proc.stderr.strip()}")


def disk_figure(
    out: Path, airspeed_kt: float, radii_ft: tuple[float, float], title: str, cli: Path = CLI
) -> Path:
    """Writes out/rotor_disk_{start,end}.csv and out/rotor_disk.png; returns the PNG."""
    if not cli.is_file():
        raise DiskError(f"{cli} missing: `cargo build --release -p spanmorph-cli`")
    csvs = []
    for which, r in zip(("start", "end"), radii_ft, strict=True):
        path = out / f"rotor_disk_{which}.csv"
        _run(
            [str(cli), "disk", "--airspeed-kt", str(airspeed_kt), "--radius-ft", str(r)]
            + ["--csv", str(path)]
        )
        csvs.append(path)
    png = out / "rotor_disk.png"
    labels = [f"{w} R = {r:g} ft" for w, r in zip(("start", "end"), radii_ft, strict=True)]
    _run(
        [sys.executable, str(PLOT), *map(str, csvs), "--png", str(png), "--labels", *labels]
        + ["--title", title]
    )
    return png
