"""The runner's command line when a flight cannot be flown or does not end well: a departure is
FAILED (exit 3) with its cause and time and what was flown; a trim the vehicle refuses, or a bad
scenario file, is one line and exit 1 with no result directory; the issue's cases (80 kt with the
study's 40 kt model, from the command line and from an edited .ssv) depart."""

from __future__ import annotations

import contextlib
import io
import json
import os
import re
import subprocess
import sys
import zipfile
from dataclasses import dataclass
from pathlib import Path

import pytest

from spanmorph_runner import cli, output

PYTHON_DIR = Path(__file__).resolve().parents[1]
ROOT = PYTHON_DIR.parent
SSP = ROOT / "dist" / "SpanMorphClosedLoop.ssp"


@dataclass
class Done:
    returncode: int
    stdout: str
    stderr: str


def runner(*args: str, ssp: Path = SSP, process: bool = False) -> Done:
    """The command line, in this process (`cli.main`, its output captured) or, `process`, as its
    own interpreter (the exit code as a shell sees it)."""
    if not ssp.is_file():
        pytest.fail(f"{ssp} missing: run `cargo run --release --bin pack`", pytrace=False)
    argv = ["--ssp", str(ssp), *args]
    if process:
        env = dict(os.environ, PYTHONPATH=str(PYTHON_DIR), MPLBACKEND="Agg")
        p = subprocess.run(
            [sys.executable, "-m", "spanmorph_runner", *argv],
            capture_output=True,
            text=True,
            timeout=600,
            env=env,
            cwd=ROOT,
        )
        return Done(p.returncode, p.stdout, p.stderr)
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = cli.main(argv)
        except SystemExit as e:  # argparse's usage errors
            code = e.code
    return Done(code, out.getvalue(), err.getvalue())


def assert_failed(proc, folder: Path, cause: str) -> dict:
    assert proc.returncode == 3, proc.stderr
    lines = [line for line in proc.stderr.splitlines() if "FAILED" in line]
    assert len(lines) == 1 and f"FAILED (departure): {cause}" in lines[0], proc.stderr
    assert "Traceback" not in proc.stderr
    s = json.loads((folder / "summary.json").read_text())
    assert s["status"] == "failed" and s["failure"]["cause"] == "departure"
    assert s["failure"]["reason"].startswith(cause)
    # The flight stopped at the departure: the signals hold what was flown, to that time.
    _, rows = output.read_signals(folder)
    assert s["stop_s"] == pytest.approx(s["failure"]["time_s"])
    assert len(rows) == round(s["stop_s"] / 0.01) + 1
    return s


def test_80kt_16000lb_with_the_study_40kt_model_departs(tmp_path: Path) -> None:
    # Issue 10: the runner used to fly this into the ground and exit 0. The 40 kt model's
    # governor and trim references are far from an 80 kt trim; the rotor speed goes first.
    proc = runner(
        "--out",
        str(tmp_path),
        "run",
        "cruise40-retract",
        "--airspeed-kt",
        "80",
        "--gross-weight-lb",
        "16000",
        "--controller-model",
        "study-40kt",
        "--no-figures",
        process=True,
    )
    (folder,) = tmp_path.glob("cruise40-retract+airspeed_kt=80+gross_weight_lb=16000*")
    s = assert_failed(proc, folder, "rotor speed")
    assert s["stop_s"] < 5.0
    assert s["airspeed_kt"] == 80.0


def test_a_pathological_gain_departs(tmp_path: Path) -> None:
    # The roll loop's proportional gain reversed: the lateral axis diverges.
    proc = runner(
        "--out",
        str(tmp_path),
        "run",
        "cruise40-retract",
        "--set",
        'controller.set."roll.kp"=-10',
        "--set",
        "limits.ground_speed_error_kt=5",
        "--no-figures",
    )
    s = assert_failed(
        proc,
        tmp_path / "cruise40-retract+roll.kp=-10+ground_speed_error_kt=5",
        "lateral ground-speed error",
    )
    assert s["limits"]["ground_speed_error_kt"] == 5.0
    assert s["stop_s"] < 30.0


def test_the_60kt_20000lb_retraction_to_22_8ft_departs_in_rotor_stall(tmp_path: Path) -> None:
    # The stall edge (docs/controller.md, scenarios/examples/stall-edge-60kt.toml): the 22.8 ft
    # rotor at 60 kt trims up to 20,050 lb, so at 20,000 lb it has no thrust to climb back what
    # the morph cost; the controller's collective passes the thrust peak and the rotor stalls.
    # The morph starts at t = 5 s instead of 30 s (everything happens 25 s earlier) to keep the
    # flight short.
    proc = runner(
        "--out",
        str(tmp_path),
        "run",
        "examples/stall-edge-60kt",
        "--morph-start-s",
        "5",
        "--duration-s",
        "80",
        "--name",
        "stall-edge",
        "--no-figures",
    )
    assert proc.returncode == 3, proc.stderr
    s = json.loads((tmp_path / "stall-edge" / "summary.json").read_text())
    reason = s["failure"]["reason"]
    assert reason.startswith("rotor speed"), reason
    stall = re.search(r"; rotor stall \(more collective, less thrust\) from t = ([\d.]+) s", reason)
    assert stall is not None, reason
    # After the morph (it ends at 35 s), before the departure (43.7 s measured).
    assert 35.0 < float(stall[1]) < s["failure"]["time_s"], reason
    assert "throttle at full from t = " in reason, reason


def _edited_ssp(tmp_path: Path, edits: dict[str, str]) -> Path:
    """A copy of the SSP with `cruise40-retract.vehicle.ssv` values replaced (name -> value)."""
    out = tmp_path / "edited.ssp"
    with zipfile.ZipFile(SSP) as src, zipfile.ZipFile(out, "w") as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "resources/cruise40-retract.vehicle.ssv":
                text = data.decode()
                for name, value in edits.items():
                    text, n = re.subn(
                        rf'(name="{re.escape(name)}">\s*<ssv:Real value=")[^"]*',
                        rf"\g<1>{value}",
                        text,
                    )
                    assert n == 1, name
                data = text.encode()
            dst.writestr(item, data)
    return out


def test_an_edited_ssv_at_80kt_flies_and_the_file_is_flown_with_a_warning(tmp_path: Path) -> None:
    # Issue 10: the SSP with only the vehicle's speed and weight edited (80 kt, 16,000 lb) used to
    # fly into the ground with exit 0. The scheduled inversion flies its 60 s retraction to
    # 22.8 ft within the acceptance bounds (20 ft of altitude; measured 5.6 ft).
    edited = _edited_ssp(
        tmp_path, {"trim.airspeed": "41.15555555555556", "mass.grossWeight": "7257.47792"}
    )
    proc = runner(
        "--out", str(tmp_path), "run", "--from-ssp", "cruise40-retract", "--no-figures", ssp=edited
    )
    assert proc.returncode == 0, proc.stderr
    s = json.loads((tmp_path / "cruise40-retract" / "summary.json").read_text())
    assert s["status"] == "ok" and s["airspeed_kt"] == pytest.approx(80.0)
    assert s["max_altitude_loss_ft"] <= 20.0
    # Without --from-ssp the scenario file is flown, and the runner says the set differs.
    proc = runner(
        "--out",
        str(tmp_path / "file"),
        "run",
        "cruise40-retract",
        "--stop",
        "0.5",
        "--no-figures",
        ssp=edited,
    )
    assert proc.returncode == 0, proc.stderr
    assert "parameter set differs from" in proc.stderr
    assert "vehicle.mass.grossWeight, vehicle.trim.airspeed" in proc.stderr


def test_a_trim_the_vehicle_refuses_is_one_line_exit_1_and_no_result(tmp_path: Path) -> None:
    # 140 kt at 22,000 lb with the rotor at 31.5 ft: full throttle cannot supply the power
    # (issue 10: refused rightly). A stale result of that name is removed too.
    name = "cruise40-retract+airspeed_kt=140+gross_weight_lb=22000+from_ft=31.5+to_ft=31.5"
    (tmp_path / name).mkdir()
    (tmp_path / name / "summary.json").write_text("{}")
    proc = runner(
        "--out",
        str(tmp_path),
        "run",
        "cruise40-retract",
        "--airspeed-kt",
        "140",
        "--gross-weight-lb",
        "22000",
        "--morph-from-ft",
        "31.5",
        "--morph-to-ft",
        "31.5",
        "--no-figures",
    )
    assert proc.returncode == 1, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), proc.stderr
    assert "vehicle: fmi2ExitInitializationMode" in lines[0]
    assert re.search("power|throttle", lines[0]), lines[0]  # the FMU's own reason, from its log
    assert not (tmp_path / name).exists()
    assert list(tmp_path.iterdir()) == []  # nor a work folder, nor a half-written result
    assert proc.stdout == ""


def test_a_bad_file_is_refused_before_the_flight_exit_1(tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text("[flight]\nairspeed_kt = 200.0\nweight_lb = 1.0\n")
    proc = runner("--out", str(tmp_path), "run", "--scenario", str(bad))
    assert proc.returncode == 1
    assert proc.stderr.splitlines() == [
        f"error: {bad}: flight.airspeed_kt: 200 is out of range 0 to 140",
        f"error: {bad}: flight.weight_lb: unknown key (did you mean flight.gross_weight_lb?)",
    ]
    assert not (tmp_path / "bad").exists()


def test_flags_that_break_a_file_are_refused_and_usage_errors_are_2(tmp_path: Path) -> None:
    proc = runner("--out", str(tmp_path), "run", "cruise40-retract", "--morph-to-ft", "35")
    assert proc.returncode == 1
    assert "morph.to_ft (from the command line): 35 is out of range 22.8 to 31.5" in proc.stderr
    proc = runner("--out", str(tmp_path), "run", "cruise40-retract", "--heave", "pid")
    assert proc.returncode == 2  # argparse: not one of the choices
    proc = runner("--out", str(tmp_path), "run", "cruise40-retract", "--set", "nonsense")
    assert proc.returncode == 2 and "expected KEY=VALUE" in proc.stderr


def test_a_scenario_file_flies_and_exits_0_and_a_set_flies_from_the_ssp(tmp_path: Path) -> None:
    proc = runner(
        "--out",
        str(tmp_path),
        "run",
        "--scenario",
        str(ROOT / "scenarios" / "examples" / "pilot-doublet.toml"),
        "--stop",
        "1",
        "--no-figures",
        "--name",
        "doublet",
    )
    assert proc.returncode == 0, proc.stderr
    s = json.loads((tmp_path / "doublet" / "summary.json").read_text())
    assert s["status"] == "ok" and s["source"].endswith("pilot-doublet.toml")
    proc = runner(
        "--out",
        str(tmp_path),
        "run",
        "--from-ssp",
        "hover-retract-pi",
        "--stop",
        "0.5",
        "--no-figures",
    )
    assert proc.returncode == 0, proc.stderr
    s = json.loads((tmp_path / "hover-retract-pi" / "summary.json").read_text())
    assert s["source"] == "SpanMorphClosedLoop.ssp, parameter set hover-retract-pi"
