"""The runner's command line when a flight cannot be flown or does not end well: a departure is
FAILED (exit 3) with its cause and time and what was flown; a trim the vehicle refuses, or a bad
scenario file, is one line and exit 1 with no result directory; the issue's cases (80 kt with the
study's 40 kt model, from the command line and from an edited .ssv) depart."""

from __future__ import annotations

import json
import re
import subprocess
import zipfile
from pathlib import Path

import pytest

from harness.paths import REPO_ROOT
from harness.runner import SSP, Done, as_process, in_process, require_ssp
from spanmorph_runner import output


def runner(
    *args: str, ssp: Path = SSP, process: bool = False
) -> Done | subprocess.CompletedProcess:
    """The command line with `--ssp ssp`, in this process (`cli.main`, its output captured) or,
    `process`, as its own interpreter (the exit code as a shell sees it)."""
    require_ssp(ssp)
    if process:
        return as_process(*args, ssp=ssp, timeout_s=600)
    return in_process("--ssp", str(ssp), *args)


def run(out: Path, *args: str, figures: bool = False, **how) -> Done | subprocess.CompletedProcess:
    """`--out OUT run ARGS...`, with `--no-figures` unless `figures`."""
    return runner("--out", str(out), "run", *args, *([] if figures else ["--no-figures"]), **how)


def summary(folder: Path) -> dict:
    return json.loads((folder / "summary.json").read_text())


def assert_failed(proc, folder: Path, cause: str) -> dict:
    assert proc.returncode == 3, proc.stderr
    lines = [line for line in proc.stderr.splitlines() if "FAILED" in line]
    assert len(lines) == 1 and f"FAILED (departure): {cause}" in lines[0], proc.stderr
    assert "Traceback" not in proc.stderr
    s = summary(folder)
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
    proc = run(
        tmp_path,
        *("cruise40-retract", "--airspeed-kt", "80", "--gross-weight-lb", "16000"),
        *("--controller-model", "study-40kt"),
        process=True,
    )
    (folder,) = tmp_path.glob("cruise40-retract+airspeed_kt=80+gross_weight_lb=16000*")
    s = assert_failed(proc, folder, "rotor speed")
    assert s["stop_s"] < 5.0
    assert s["airspeed_kt"] == 80.0


def test_a_pathological_gain_departs(tmp_path: Path) -> None:
    # The roll loop's proportional gain reversed: the lateral axis diverges.
    proc = run(
        tmp_path,
        *("cruise40-retract", "--set", 'controller.set."roll.kp"=-10'),
        *("--set", "limits.ground_speed_error_kt=5"),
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
    proc = run(
        tmp_path,
        *("examples/stall-edge-60kt", "--morph-start-s", "5", "--duration-s", "80"),
        *("--name", "stall-edge"),
    )
    assert proc.returncode == 3, proc.stderr
    s = summary(tmp_path / "stall-edge")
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
    proc = run(tmp_path, "--from-ssp", "cruise40-retract", ssp=edited)
    assert proc.returncode == 0, proc.stderr
    s = summary(tmp_path / "cruise40-retract")
    assert s["status"] == "ok" and s["airspeed_kt"] == pytest.approx(80.0)
    assert s["max_altitude_loss_ft"] <= 20.0
    # Without --from-ssp the scenario file is flown, and the runner says the set differs.
    proc = run(tmp_path / "file", "cruise40-retract", "--stop", "0.5", ssp=edited)
    assert proc.returncode == 0, proc.stderr
    assert "parameter set differs from" in proc.stderr
    assert "vehicle.mass.grossWeight, vehicle.trim.airspeed" in proc.stderr


def test_a_trim_the_vehicle_refuses_is_one_line_exit_1_and_no_result(tmp_path: Path) -> None:
    # 140 kt at 22,000 lb with the rotor at 31.5 ft: full throttle cannot supply the power
    # (issue 10: refused rightly). A stale result of that name is removed too.
    name = "cruise40-retract+airspeed_kt=140+gross_weight_lb=22000+from_ft=31.5+to_ft=31.5"
    (tmp_path / name).mkdir()
    (tmp_path / name / "summary.json").write_text("{}")
    proc = run(
        tmp_path,
        *("cruise40-retract", "--airspeed-kt", "140", "--gross-weight-lb", "22000"),
        *("--morph-from-ft", "31.5", "--morph-to-ft", "31.5"),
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
    proc = run(tmp_path, "--scenario", str(bad), figures=True)
    assert proc.returncode == 1
    assert proc.stderr.splitlines() == [
        f"error: {bad}: flight.airspeed_kt: 200 is out of range 0 to 140",
        f"error: {bad}: flight.weight_lb: unknown key (did you mean flight.gross_weight_lb?)",
    ]
    assert not (tmp_path / "bad").exists()


def test_flags_that_break_a_file_are_refused_and_usage_errors_are_2(tmp_path: Path) -> None:
    proc = run(tmp_path, "cruise40-retract", "--morph-to-ft", "35", figures=True)
    assert proc.returncode == 1
    assert "morph.to_ft (from the command line): 35 is out of range 22.8 to 31.5" in proc.stderr
    proc = run(tmp_path, "cruise40-retract", "--heave", "pid", figures=True)
    assert proc.returncode == 2  # argparse: not one of the choices
    proc = run(tmp_path, "cruise40-retract", "--set", "nonsense", figures=True)
    assert proc.returncode == 2 and "expected KEY=VALUE" in proc.stderr


def test_a_scenario_file_flies_and_exits_0_and_a_set_flies_from_the_ssp(tmp_path: Path) -> None:
    doublet = REPO_ROOT / "scenarios" / "examples" / "pilot-doublet.toml"
    proc = run(tmp_path, "--scenario", str(doublet), "--stop", "1", "--name", "doublet")
    assert proc.returncode == 0, proc.stderr
    s = summary(tmp_path / "doublet")
    assert s["status"] == "ok" and s["source"].endswith("pilot-doublet.toml")
    proc = run(tmp_path, "--from-ssp", "hover-retract-pi", "--stop", "0.5")
    assert proc.returncode == 0, proc.stderr
    s = summary(tmp_path / "hover-retract-pi")
    assert s["source"] == "SpanMorphClosedLoop.ssp, parameter set hover-retract-pi"
