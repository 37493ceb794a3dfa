"""Smoke test of the scenario runner's command line and its per-run outputs, on a short run."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest

from harness.runner import as_process as runner
from spanmorph_runner import output

FIGURES = ["radius_thrust_torque", "controls", "attitudes", "flapping", "ground_speeds", "rpm"]
SCENARIOS = ["cruise40-retract", "cruise40-extend", "hover-retract-pi", "hover-retract-pii"] + [
    f"cruise40-{k}-{d}s-{c}"
    for k in ("retract", "extend")
    for d in (30, 60, 90)
    for c in ("pi", "pii")
]


@pytest.fixture(scope="module")
def short_run(
    ssp: Path, tmp_path_factory: pytest.TempPathFactory
) -> tuple[Path, subprocess.CompletedProcess]:
    out = tmp_path_factory.mktemp("results")
    proc = runner(
        "--out", str(out), "run", "cruise40-retract", "--stop", "2", "--progress", "--csv"
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    return out / "cruise40-retract", proc


def test_list_names_every_scenario(ssp: Path) -> None:
    proc = runner("list")
    assert proc.returncode == 0, proc.stderr
    listed = [line.split()[0] for line in proc.stdout.splitlines() if line.strip()]
    assert listed == SCENARIOS or sorted(listed) == sorted(SCENARIOS)


def test_unknown_scenario_is_an_error_naming_it(ssp: Path, tmp_path: Path) -> None:
    proc = runner("--out", str(tmp_path), "run", "cruise99-nothing", "--stop", "1")
    assert proc.returncode == 1
    assert "cruise99-nothing" in proc.stderr


def test_run_without_scenario_is_a_usage_error(ssp: Path, tmp_path: Path) -> None:
    assert runner("--out", str(tmp_path), "run").returncode == 2


def test_csv_has_every_signal_with_units(short_run) -> None:
    folder, _ = short_run
    lines = (folder / "signals.csv").read_text().splitlines()
    header = lines[0].split(",")
    assert header[0] == "time [s]"
    for col in [
        "vehicle.altitude [m]",
        "vehicle.rotor.thrust [N]",
        "vehicle.rotor.omega [rad/s]",
        "vehicle.euler.theta [rad]",
        "controller.stick.collective [%]",
        "actuator.rotor.radius [m]",
    ]:
        assert col in header, col
    assert all(" [" in h and h.endswith("]") for h in header)
    assert len(lines) == 1 + 201  # t = 0 and 200 steps of 0.01 s
    last = [float(x) for x in lines[-1].split(",")]
    assert last[0] == pytest.approx(2.0, abs=1e-12)
    assert len(last) == len(header)


def test_parquet_holds_the_csv_signals_to_the_bit(short_run) -> None:
    """signals.parquet (always written) and signals.csv (`--csv`): the same columns, the same
    doubles (the CSV's shortest round-trip decimals read back to the Parquet's bits)."""
    folder, _ = short_run
    header, data = output.read_signals(folder / "signals.parquet")
    csv_header, csv = output.read_csv(folder / "signals.csv")
    assert header == csv_header
    assert data.shape == csv.shape == (201, len(header))
    same = (data.view(np.uint64) == csv.view(np.uint64)) | ((data == 0) & (csv == 0))
    assert same.all()
    # Smaller than the text, as the point of the default (measured: about a quarter).
    assert (folder / "signals.parquet").stat().st_size < (folder / "signals.csv").stat().st_size


def test_png_figures_written(short_run) -> None:
    folder, _ = short_run
    for name in FIGURES:
        data = (folder / f"{name}.png").read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n", name
        assert len(data) > 10_000, name  # a plotted figure, not an empty canvas


def test_summary_json_and_printed_table(short_run) -> None:
    folder, proc = short_run
    s = json.loads((folder / "summary.json").read_text())
    for key in [
        "max_altitude_loss_ft",
        "max_altitude_loss_time_s",
        "final_altitude_error_ft",
        "worst_ground_speed_error_kt",
        "worst_heading_error_deg",
        "rpm_excursion",
        "trim_start",
        "trim_end",
        "closed_loop_end",
    ]:
        assert key in s, key
    assert s["stop_s"] == pytest.approx(2.0)
    for table in ("trim_start", "trim_end"):
        assert {
            "theta0_deg",
            "theta1s_deg",
            "theta1c_deg",
            "theta0TR_deg",
            "phi_deg",
            "theta_deg",
            "P_induced_hp",
            "P_profile_hp",
            "P_total_hp",
        } <= set(s[table])
    # The end-radius trim is a different flight condition: 22.8 ft needs more collective (a
    # smaller disk at the same thrust), so the two tables cannot be copies of each other.
    assert s["trim_end"]["theta0_deg"] > s["trim_start"]["theta0_deg"]
    assert "max altitude loss" in proc.stdout and "cruise40-retract" in proc.stdout
    assert "[" in proc.stderr and "100.0 %" in proc.stderr  # the progress bar ran to the end


def test_relative_out_folder(ssp: Path, tmp_path: Path) -> None:
    # fmpy builds file URIs for the resources: a relative results folder must still work.
    proc = runner(
        "--out", "rel", "run", "cruise40-extend", "--stop", "0.5", "--no-figures", cwd=tmp_path
    )
    assert proc.returncode == 0, proc.stderr
    assert (tmp_path / "rel" / "cruise40-extend" / "signals.parquet").is_file()
