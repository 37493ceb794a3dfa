"""Eigenvalues vs R_span, open and closed loop, from the project's own commands.

Open loop: the vehicle trimmed and linearised by `spanmorph linearize` at each radius,
eigenvalues of the full state matrix A. Closed loop: `spanmorph robustness`, the controller
with the gains and options the controller FMU ships (`Gains::default()`, `Options::default()`:
outer loop on, PII heave) built on the reduced model at the nominal radius (26.8 ft, the radius
of the FMU's `inversion_40kt.json` / `inversion_hover.json`) and closed around the reduced model
linearised at each radius. Both are drawn by one function, one colour per radius.
"""

from __future__ import annotations

import csv
import json
import subprocess
import tempfile
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

RADII_FT = [22.8, 24.0, 25.4, 26.8, 28.4, 30.0, 31.5]
# The radius the packer trims and linearises at for the controller FMU's inversion models.
NOMINAL_RADIUS_FT = 26.8
# Poles below this natural frequency are the "low-frequency" set of the tables (the same
# boundary as `spanmorph robustness --low-frequency-rad-per-s`' default).
LOW_FREQUENCY_RAD_PER_S = 1.0
# Eigenvalues closer than this to the origin (the position and heading integrators of the
# open-loop vehicle) have no damping ratio.
ZERO_POLE_PER_S = 1e-6
# Low-frequency window of the right panel, 1/s and rad/s.
ZOOM_RE = (-1.5, 0.6)
ZOOM_IM = 1.2
SUBPROCESS_TIMEOUT_S = 600


class EigenError(RuntimeError):
    """The linearisation or robustness command failed or is missing."""


def condition_name(airspeed_kt: float) -> str:
    return "hover" if airspeed_kt == 0 else f"{airspeed_kt:.0f}kt"


def condition_label(airspeed_kt: float) -> str:
    return "hover" if airspeed_kt == 0 else f"{airspeed_kt:.0f} kt"


def _require(cli: Path) -> None:
    if not cli.is_file():
        raise EigenError(f"{cli} missing: `cargo build --release -p spanmorph-cli`")


def _run(cli: Path, args: list[str], what: str) -> None:
    """Runs `spanmorph <args>`; a failure raises EigenError naming `what` and the reason."""
    _require(cli)
    proc = subprocess.run(
        [str(cli), *args], capture_output=True, text=True, timeout=SUBPROCESS_TIMEOUT_S
    )
    if proc.returncode != 0:
        raise EigenError(f"{what}: {proc.stderr.strip()}")


def open_loop(cli: Path, airspeed_kt: float, radius_ft: float) -> np.ndarray:
    with tempfile.TemporaryDirectory() as tmp:
        prefix = Path(tmp) / "lin"
        _run(
            cli,
            ["linearize", "--airspeed-kt", str(airspeed_kt), "--radius-ft", str(radius_ft)]
            + ["--out", str(prefix)],
            f"linearize at {radius_ft} ft, {airspeed_kt} kt",
        )
        a = np.asarray(json.loads(Path(f"{prefix}_full.json").read_text())["a"], dtype=float)
    return np.linalg.eigvals(a)


def read_robustness_csv(path: Path) -> dict[str, dict[float, np.ndarray]]:
    """The CSV of `spanmorph robustness` as {system: {radius_ft: complex eigenvalues}}."""
    rows: dict[str, dict[float, list[complex]]] = defaultdict(lambda: defaultdict(list))
    with path.open(newline="") as f:
        for row in csv.DictReader(f):
            rows[row["system"]][float(row["radius_ft"])].append(
                complex(float(row["re_per_s"]), float(row["im_rad_per_s"]))
            )
    return {s: {r: np.asarray(v) for r, v in sorted(by.items())} for s, by in rows.items()}


def closed_loop(cli: Path, airspeed_kt: float, radii_ft: list[float]) -> dict[float, np.ndarray]:
    """Closed-loop eigenvalues at each radius, from one `spanmorph robustness` run."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "robustness.csv"
        _run(
            cli,
            [
                "robustness",
                "--airspeed-kt",
                str(airspeed_kt),
                "--radius-ft",
                str(NOMINAL_RADIUS_FT),
                "--radii-ft",
                ",".join(str(r) for r in radii_ft),
                "--low-frequency-rad-per-s",
                str(LOW_FREQUENCY_RAD_PER_S),
                "--csv",
                str(path),
            ],
            f"robustness at {airspeed_kt} kt",
        )
        closed = read_robustness_csv(path).get("closed", {})
    missing = [r for r in radii_ft if r not in closed]
    if missing:
        raise EigenError(f"robustness wrote no closed-loop eigenvalues at {missing} ft")
    return {r: closed[r] for r in radii_ft}


def _damping(ev: np.ndarray) -> np.ndarray:
    """Damping ratios -Re/|lambda| of the poles away from the origin."""
    wn = np.abs(ev)
    ev = ev[wn > ZERO_POLE_PER_S]
    return -ev.real / np.abs(ev)


def mode_table(data: dict[float, np.ndarray]) -> list[dict]:
    """Per radius: largest real part, least damping ratio of all poles and of the slow ones."""
    rows = []
    for r, ev in data.items():
        slow = ev[np.abs(ev) < LOW_FREQUENCY_RAD_PER_S]
        z_all, z_slow = _damping(ev), _damping(slow)
        rows.append(
            {
                "radius_ft": r,
                "max_real_per_s": float(ev.real.max()),
                "min_damping_ratio": float(z_all.min()) if z_all.size else None,
                "min_damping_ratio_low_frequency": float(z_slow.min()) if z_slow.size else None,
                "poles": int(ev.size),
            }
        )
    return rows


def plot(data: dict[float, np.ndarray], title: str, png: Path) -> None:
    """Both panels (all modes, low-frequency zoom), one colour per radius."""
    fig, (ax, axz) = plt.subplots(1, 2, figsize=(10.0, 4.2))
    cmap = plt.get_cmap("viridis")
    for k, (r, ev) in enumerate(data.items()):
        c = cmap(k / max(len(data) - 1, 1))
        for a in (ax, axz):
            a.plot(ev.real, ev.imag, "x", color=c, label=f"{r:.1f} ft" if a is ax else None)
    axz.set_xlim(*ZOOM_RE)
    axz.set_ylim(-ZOOM_IM, ZOOM_IM)
    for a, t in ((ax, "all modes"), (axz, "low-frequency modes")):
        a.axvline(0.0, color="k", linewidth=0.6)
        a.set_xlabel("real, 1/s")
        a.set_ylabel("imaginary, rad/s")
        a.grid(True, alpha=0.3)
        a.set_title(t, fontsize=9)
    ax.legend(fontsize=7, title="R_span")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    png.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(png, dpi=110)
    plt.close(fig)


def _write(out: Path, stem: str, data: dict[float, np.ndarray], title: str, meta: dict) -> Path:
    png = out / f"{stem}.png"
    plot(data, title, png)
    doc = {
        **meta,
        "eigenvalues": {
            f"{r:.1f}": [[float(e.real), float(e.imag)] for e in ev] for r, ev in data.items()
        },
        "table": mode_table(data),
    }
    (out / f"{stem}.json").write_text(json.dumps(doc, indent=1))
    return png


def sweep(cli: Path, out: Path, airspeed_kt: float, radii_ft: list[float] = RADII_FT) -> Path:
    """Open loop at every radius -> open_loop_eigenvalues_<cond>.png / .json."""
    out.mkdir(parents=True, exist_ok=True)
    data = {r: open_loop(cli, airspeed_kt, r) for r in radii_ft}
    return _write(
        out,
        f"open_loop_eigenvalues_{condition_name(airspeed_kt)}",
        data,
        f"Open-loop eigenvalues vs R_span, {condition_label(airspeed_kt)}",
        {"system": "open loop, full vehicle model", "airspeed_kt": airspeed_kt},
    )


def closed_sweep(
    cli: Path, out: Path, airspeed_kt: float, radii_ft: list[float] = RADII_FT
) -> Path:
    """Closed loop at every radius -> closed_loop_eigenvalues_<cond>.png / .json."""
    out.mkdir(parents=True, exist_ok=True)
    data = closed_loop(cli, airspeed_kt, radii_ft)
    return _write(
        out,
        f"closed_loop_eigenvalues_{condition_name(airspeed_kt)}",
        data,
        f"Closed-loop eigenvalues vs R_span, {condition_label(airspeed_kt)} "
        f"(controller on the {NOMINAL_RADIUS_FT} ft model)",
        {
            "system": "closed loop, default controller around the reduced vehicle model",
            "airspeed_kt": airspeed_kt,
            "nominal_radius_ft": NOMINAL_RADIUS_FT,
        },
    )
