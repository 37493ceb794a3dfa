"""The runner's `eigen` sub-command, closed-loop part: `spanmorph robustness` at two radii,
the figure and the JSON it writes; and the per-radius table against closed-form damping ratios."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from harness.paths import REPO_ROOT, cli_binary
from harness.runner import as_process
from spanmorph_runner.eigen import mode_table

# The release binary if built, else the debug one `cargo test --workspace` leaves (fast enough:
# three trims and linearisations).
CLI = cli_binary() or REPO_ROOT / "target" / "release" / "spanmorph"
RADII_FT = ["22.8", "31.5"]
# 8 states of the reduced vehicle plus the controller states in the loop with the shipped
# options (outer loop on, PII): the 16 of the law less the governor integral, which the
# reduced plant (no rotor speed) leaves out (crates/fcs/src/analysis.rs).
CLOSED_LOOP_POLES = 8 + 15


@pytest.fixture(scope="module")
def closed_40kt(tmp_path_factory: pytest.TempPathFactory) -> Path:
    if not CLI.is_file():
        pytest.fail(f"{CLI} missing: `cargo build --release -p spanmorph-cli`", pytrace=False)
    out = tmp_path_factory.mktemp("results")
    proc = as_process(
        *("--out", str(out), "eigen", "--loop", "closed", "--airspeed-kt", "40"),
        *("--cli", str(CLI), "--radii-ft", *RADII_FT),
        ssp=None,
    )
    assert proc.returncode == 0, proc.stderr
    return out / "eigen"


def test_closed_loop_files_are_written(closed_40kt: Path) -> None:
    png = closed_40kt / "closed_loop_eigenvalues_40kt.png"
    assert png.is_file() and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (closed_40kt / "closed_loop_eigenvalues_40kt.json").is_file()
    # Only the closed loop was asked for.
    assert not list(closed_40kt.glob("open_loop_*"))


def test_closed_loop_json_has_every_radius_and_its_table(closed_40kt: Path) -> None:
    doc = json.loads((closed_40kt / "closed_loop_eigenvalues_40kt.json").read_text())
    assert sorted(doc["eigenvalues"]) == RADII_FT
    for r in RADII_FT:
        assert len(doc["eigenvalues"][r]) == CLOSED_LOOP_POLES
    assert [row["radius_ft"] for row in doc["table"]] == [float(r) for r in RADII_FT]
    for row in doc["table"]:
        ev = np.asarray(doc["eigenvalues"][f"{row['radius_ft']:.1f}"])
        assert row["max_real_per_s"] == ev[:, 0].max()
        assert 0.0 < row["min_damping_ratio"] <= 1.0


def test_every_closed_loop_eigenvalue_is_stable(closed_40kt: Path) -> None:
    doc = json.loads((closed_40kt / "closed_loop_eigenvalues_40kt.json").read_text())
    for r, ev in doc["eigenvalues"].items():
        re = np.asarray(ev)[:, 0]
        # Independent fact: the design places every closed-loop root in the left half-plane
        # (docs/controller.md: filters, error dynamics and outer loop all at negative real
        # parts, the slowest the PII root at -0.1 1/s) and the radius sweep is meant to show
        # that it stays there; strict < 0, no margin granted.
        assert (re < 0.0).all(), f"{r} ft: unstable closed-loop root {re.max():+.4g} 1/s"


def test_mode_table_matches_closed_form_damping() -> None:
    # -0.3 +- 0.4i: |lambda| = 0.5, zeta = 0.3 / 0.5 = 0.6; -2 (real): zeta = 1; the pole at
    # the origin has no damping ratio and is left out; +0.1: zeta = -1 (unstable real root).
    ev = np.array([-0.3 + 0.4j, -0.3 - 0.4j, -2.0, 0.0])
    (row,) = mode_table({26.8: ev})
    assert row["max_real_per_s"] == 0.0
    assert row["min_damping_ratio"] == pytest.approx(0.6, abs=1e-12)  # rounding only
    assert row["min_damping_ratio_low_frequency"] == pytest.approx(0.6, abs=1e-12)
    (row,) = mode_table({26.8: np.array([0.1, -2.0])})
    assert row["min_damping_ratio"] == pytest.approx(-1.0, abs=1e-12)
    # -2 is outside |lambda| < 1: the slow set is the unstable root alone.
    assert row["min_damping_ratio_low_frequency"] == pytest.approx(-1.0, abs=1e-12)
