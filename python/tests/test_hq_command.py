"""The `hq` command of the runner: bad arguments, the output schema, and short sweeps through the
FMUs (closed loop: the three FMUs of the SSP; open loop: the vehicle alone with its stabilising
loop) whose identified responses match the linear models where the coherence is at least 0.8.

Short sweeps (40 s each instead of 150 s) keep the cost to tens of seconds; the full cases of
`docs/handling_qualities.md` are `python -m spanmorph_runner.hq.campaign`, not a test."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import pytest

from harness.paths import REPO_ROOT, cli_binary
from harness.runner import SSP, as_process

CLI = cli_binary() or REPO_ROOT / "target" / "release" / "spanmorph"
AXES = ("roll", "pitch", "yaw", "heave")
AXIS_KEYS = {"bandwidth_rad_s", "phase_delay_s", "level", "level_note", "fit"}
FIT_KEYS = {"max_magnitude_error_db", "max_phase_error_deg", "points", "band_rad_s"}


def hq(*args: str, timeout_s: float = 600.0) -> subprocess.CompletedProcess:
    return as_process("hq", *args, timeout_s=timeout_s)


def one_line_error(proc: subprocess.CompletedProcess) -> str:
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1, proc.stderr
    assert "Traceback" not in proc.stderr
    return lines[0]


@pytest.mark.parametrize(
    "args, names",
    [
        (["--airspeed-kt", "40", "--radius-ft", "40", "--loop", "closed"], "--radius-ft"),
        (["--airspeed-kt", "-5", "--radius-ft", "26.8", "--loop", "open"], "--airspeed-kt"),
        (["--airspeed-kt", "40", "--radius-ft", "26.8", "--loop", "sideways"], "--loop"),
        (["--airspeed-kt", "40", "--radius-ft", "26.8"], "--loop"),
        (
            ["--airspeed-kt", "40", "--radius-ft", "26.8", "--loop", "open", "--sweep-s", "5"],
            "--sweep-s",
        ),
    ],
)
def test_bad_arguments_give_one_line_and_exit_2(args, names, tmp_path: Path) -> None:
    proc = hq(*args, "--out", str(tmp_path))
    assert proc.returncode == 2
    assert names in one_line_error(proc)
    assert not (tmp_path / "hq.json").exists()


def test_closed_loop_outside_the_envelope_is_refused(tmp_path: Path) -> None:
    if not (SSP.is_file() and CLI.is_file()):
        pytest.fail(f"{SSP} or {CLI} missing: pack and build spanmorph-cli", pytrace=False)
    proc = hq(
        "--airspeed-kt",
        "170",
        "--radius-ft",
        "26.8",
        "--loop",
        "closed",
        "--cli",
        str(CLI),
        "--out",
        str(tmp_path),
    )
    assert proc.returncode == 1
    assert "outside 0 to 160 kt" in one_line_error(proc)
    assert not (tmp_path / "hq.json").exists()


@pytest.fixture(scope="module", params=["closed", "open"])
def short_case(request, tmp_path_factory) -> tuple[str, Path, dict]:
    if not (SSP.is_file() and CLI.is_file()):
        pytest.fail(f"{SSP} or {CLI} missing: pack and build spanmorph-cli", pytrace=False)
    out = tmp_path_factory.mktemp(f"hq-{request.param}")
    proc = hq(
        "--airspeed-kt",
        "40",
        "--radius-ft",
        "26.8",
        "--loop",
        request.param,
        "--sweep-s",
        "40",
        "--cli",
        str(CLI),
        "--out",
        str(out),
    )
    assert proc.returncode == 0, proc.stderr
    return request.param, out, json.loads((out / "hq.json").read_text())


def test_output_schema_and_figures(short_case) -> None:
    loop, out, r = short_case
    assert r["case"] == {"airspeed_kt": 40.0, "radius_ft": 26.8, "loop": loop}
    assert set(r["axes"]) == set(AXES)
    for axis in AXES:
        v = r["axes"][axis]
        assert AXIS_KEYS <= set(v), (axis, sorted(v))
        assert FIT_KEYS <= set(v["fit"]), (axis, sorted(v["fit"]))
        assert v["fit"]["band_rad_s"] == [0.4, 10.0]
    h = r["axes"]["heave"]
    assert h["time_constant_s"] > 0 and h["time_delay_s"] >= 0 and h["level"] in (1, 2, 3)
    for name in ("bode.png", "ads33e.png", "height_response.png"):
        assert (out / name).stat().st_size > 10_000, name


def test_roll_sweep_matches_the_linear_model_where_coherent(short_case) -> None:
    loop, _, r = short_case
    fit = r["axes"]["roll"]["fit"]
    assert fit["points"] >= 10, fit
    tol_db, tol_deg = TOLERANCE[loop]
    assert fit["max_magnitude_error_db"] < tol_db, fit
    assert fit["max_phase_error_deg"] < tol_deg, fit


# Largest magnitude (dB) and phase (deg) error of the roll sweep over 0.4-10 rad/s where the
# coherence is >= 0.8. Closed loop: the co-simulation exchanges the sticks one communication step
# late and holds them over the next (15 ms in the loop and on the command path), which the
# continuous linear model does not have: up to 10 rad/s * 15 ms = 8.6 deg; measured 0.31 dB and
# 7.6 deg with 40 s sweeps; limit 1 dB, 12 deg. Open loop: the stick is held over each step
# (5 ms, 2.9 deg at 10 rad/s) and the short record leaks where the coherence just passes 0.8;
# measured 0.55 dB and 5.9 deg; limit 1.5 dB, 10 deg.
TOLERANCE = {"closed": (1.0, 12.0), "open": (1.5, 10.0)}
