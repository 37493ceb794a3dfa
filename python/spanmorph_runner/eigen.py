"""Open-loop eigenvalues vs R_span: the vehicle trimmed and linearised by the project's
`spanmorph linearize` command at each radius, eigenvalues of the full state matrix A."""

from __future__ import annotations

import json
import subprocess
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

RADII_FT = [22.8, 24.0, 25.4, 26.8, 28.4, 30.0, 31.5]


class EigenError(RuntimeError):
    """The linearisation command failed or is missing."""


def open_loop(cli: Path, airspeed_kt: float, radius_ft: float) -> np.ndarray:
    if not cli.is_file():
        raise EigenError(f"{cli} missing: `cargo build --release -p spanmorph-cli`")
    with tempfile.TemporaryDirectory() as tmp:
        prefix = Path(tmp) / "lin"
        proc = subprocess.run(
            [
                str(cli),
                "linearize",
                "--airspeed-kt",
                str(airspeed_kt),
                "--radius-ft",
                str(radius_ft),
                "--out",
                str(prefix),
            ],
            capture_output=True,
            text=True,
            timeout=600,
        )
        if proc.returncode != 0:
            raise EigenError(
                f"linearize at {radius_ft} ft, {airspeed_kt} kt: {proc.stderr.strip()}"
            )
        a = np.asarray(json.loads(Path(f"{prefix}_full.json").read_text())["a"], dtype=float)
    return np.linalg.eigvals(a)


def sweep(cli: Path, out: Path, airspeed_kt: float) -> Path:
    out.mkdir(parents=True, exist_ok=True)
    data = {r: open_loop(cli, airspeed_kt, r) for r in RADII_FT}
    fig, (ax, axz) = plt.subplots(1, 2, figsize=(10.0, 4.2))
    cmap = plt.get_cmap("viridis")
    for k, (r, ev) in enumerate(data.items()):
        c = cmap(k / (len(data) - 1))
        for a in (ax, axz):
            a.plot(ev.real, ev.imag, "x", color=c, label=f"{r:.1f} ft" if a is ax else None)
    axz.set_xlim(-1.5, 0.6)
    axz.set_ylim(-1.2, 1.2)
    for a, t in ((ax, "all modes"), (axz, "low-frequency modes")):
        a.axvline(0.0, color="k", linewidth=0.6)
        a.set_xlabel("real, 1/s")
        a.set_ylabel("imaginary, rad/s")
        a.grid(True, alpha=0.3)
        a.set_title(t, fontsize=9)
    ax.legend(fontsize=7, title="R_span")
    fig.suptitle(f"Open-loop eigenvalues vs R_span, {airspeed_kt:.0f} kt", fontsize=10)
    fig.tight_layout()
    name = "hover" if airspeed_kt == 0 else f"{airspeed_kt:.0f}kt"
    png = out / f"open_loop_eigenvalues_{name}.png"
    fig.savefig(png, dpi=110)
    plt.close(fig)
    (out / f"open_loop_eigenvalues_{name}.json").write_text(
        json.dumps(
            {f"{r:.1f}": [[float(e.real), float(e.imag)] for e in ev] for r, ev in data.items()},
            indent=1,
        )
    )
    return png
