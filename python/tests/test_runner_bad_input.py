"""The runner never misleads: every bad argument or file of every subcommand is one line on stderr
and a non-zero exit, never a traceback; a flight that does not complete (refused, interrupted)
leaves nothing in --out, a completed one only its result folder; --ssp / --out go before or after
the subcommand; the progress bar's elapsed time runs; `report` tells a missing run from a missing
figure; ecos leaves nothing in the temporary folder."""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
import zipfile
from pathlib import Path

import pytest

from harness.paths import REPO_ROOT
from harness.runner import ENV, SSP, Done, as_process, command
from harness.runner import in_process as runner
from spanmorph_runner import cli


def assert_one_line(done: Done, code: int, *fragments: str) -> str:
    """Exit `code`, exactly one line on stderr naming every fragment, no traceback."""
    assert done.returncode == code, done.stderr
    lines = done.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: "), done.stderr
    assert "Traceback" not in done.stderr
    for f in fragments:
        assert f in lines[0], (f, lines[0])
    return lines[0]


def hidden_or_any(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir()) if folder.exists() else []


# --- bad arguments, no flight ------------------------------------------------------------------


@pytest.mark.parametrize(
    ("args", "code", "fragments"),
    [
        # unknown flags, on the main parser and a subcommand's
        (["run", "cruise40-retract", "--bogus"], 2, ["unrecognized arguments: --bogus"]),
        (["--bogus", "list"], 2, ["--bogus"]),
        (["fly"], 2, ["invalid choice: 'fly'"]),
        # bad numbers
        (["run", "cruise40-retract", "--stop", "abc"], 2, ["--stop", "'abc' is not a number"]),
        (["run", "cruise40-retract", "--stop", "0"], 2, ["--stop", "> 0"]),
        (["run", "cruise40-retract", "--step", "0"], 2, ["--step", "> 0"]),
        (["run", "cruise40-retract", "--step", "nan"], 2, ["--step", "finite"]),
        (["run", "cruise40-retract", "--step", "-0.01"], 2, ["--step", "> 0"]),
        (["run", "cruise40-retract", "--jobs", "0"], 2, ["--jobs", "at least 1"]),
        (["run", "cruise40-retract", "--jobs", "two"], 2, ["--jobs", "not a whole number"]),
        (["run", "cruise40-retract", "--stop", "0.015"], 2, ["not a whole number of 0.01 s"]),
        (["run", "cruise40-retract", "--airspeed-kt", "nan"], 2, ["--airspeed-kt", "finite"]),
        (["run", "cruise40-retract", "--name", "../elsewhere"], 2, ["--name", "not a path"]),
        (["run", "a", "b", "--name", "x"], 2, ["--name names one flight"]),
        (["eigen", "--airspeed-kt", "inf"], 2, ["--airspeed-kt", "finite"]),
        (["eigen", "--loop", "half"], 2, ["--loop", "invalid choice"]),
        (["hq", "--airspeed-kt", "abc"], 2, ["--airspeed-kt", "not a number"]),
        (["hq", "--airspeed-kt", "40", "--radius-ft", "40", "--loop", "open"], 2, ["22.8-31.5"]),
        (["hq", "--airspeed-kt", "40", "--radius-ft", "26.8", "--loop", "half"], 2, ["--loop"]),
        (["hq", "--airspeed-kt", "40"], 2, ["--radius-ft"]),
        (["acceptance", "--jobs", "0"], 2, ["--jobs", "at least 1"]),
        (["acceptance", "--speeds", "40,x"], 2, ["--speeds", "comma-separated"]),
        (["acceptance", "--masters", "fmpy,simulink"], 2, ["--masters simulink"]),
        (["scenarios", "--check"], 2, ["--check"]),
    ],
)
def test_bad_arguments_are_one_line(ssp: Path, tmp_path: Path, args, code, fragments) -> None:
    done = runner("--ssp", str(ssp), "--out", str(tmp_path / "out"), *args)
    assert_one_line(done, code, *fragments)
    assert done.stdout == ""
    assert hidden_or_any(tmp_path / "out") == []  # nothing started, nothing written


def test_missing_and_wrong_kind_of_files_are_one_line(ssp: Path, tmp_path: Path) -> None:
    a_file = tmp_path / "a-file"
    a_file.write_text("not a folder")
    a_dir = tmp_path / "a-dir"
    a_dir.mkdir()
    out = ["--out", str(tmp_path / "out")]
    cases = [
        # missing files
        (["--ssp", str(tmp_path / "none.ssp"), "list"], 1, ["none.ssp", "not a readable SSP"]),
        (
            ["--ssp", str(ssp), *out, "run", "--scenario", str(tmp_path / "none.toml")],
            1,
            [
                "none.toml",
                "No such file",
            ],
        ),
        (
            ["--ssp", str(ssp), "scenarios", "--check", str(tmp_path / "none.toml")],
            1,
            ["none.toml"],
        ),
        (["--ssp", str(ssp), *out, "sweep", "--cli", str(tmp_path / "none")], 1, ["--cli", "none"]),
        (["--ssp", str(ssp), *out, "eigen", "--cli", str(tmp_path / "none")], 1, ["--cli", "none"]),
        (["--out", str(tmp_path / "no-results"), "report"], 1, ["no results folder", "run --all"]),
        (["--ssp", str(ssp), *out, "acceptance", "--table-only"], 1, ["acceptance.json"]),
        # a folder where a file is expected
        (["--ssp", str(a_dir), "list"], 1, ["a-dir", "not a readable SSP"]),
        (["--ssp", str(ssp), *out, "run", "--scenario", str(a_dir)], 1, ["a folder"]),
        (["--ssp", str(ssp), "scenarios", "--check", str(a_dir)], 1, ["a-dir"]),
        (["--ssp", str(ssp), *out, "report", "--doc", str(a_dir)], 2, ["--doc", "a folder"]),
        # a file where a folder is expected: --out cannot be written
        (
            ["--ssp", str(ssp), "--out", str(a_file / "x"), "run", "cruise40-retract"],
            1,
            [
                "--out",
                "not a writable folder",
            ],
        ),
        (
            ["--ssp", str(ssp), "--out", str(a_file), "acceptance", "--speeds", "40"],
            1,
            ["not a writable folder"],
        ),
    ]
    for args, code, fragments in cases:
        assert_one_line(runner(*args), code, *fragments)
    assert a_file.read_text() == "not a folder"
    assert hidden_or_any(tmp_path / "out") == []


def _truncated_fmu_ssp(tmp_path: Path) -> Path:
    """The SSP with the controller's FMU cut to half its length (a broken download)."""
    out = tmp_path / "truncated.ssp"
    with zipfile.ZipFile(SSP) as src, zipfile.ZipFile(out, "w") as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename.endswith("DynamicInversionFCS.fmu"):
                data = data[: len(data) // 2]
            dst.writestr(item, data)
    return out


def test_a_bad_ssp_is_one_line_and_leaves_nothing(ssp: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    bad = _truncated_fmu_ssp(tmp_path)
    done = runner("--ssp", str(bad), "--out", str(out), "run", "cruise40-retract", "--stop", "0.1")
    assert_one_line(done, 1, "DynamicInversionFCS.fmu", "not a readable FMU")
    assert hidden_or_any(out) == []  # no result folder, no work folder
    not_zip = tmp_path / "not-an.ssp"
    not_zip.write_text("<ssd/>")
    done = runner("--ssp", str(not_zip), "--out", str(out), "run", "cruise40-retract")
    assert_one_line(done, 1, "not-an.ssp", "not a readable SSP")


def test_a_bad_scenario_file_is_one_line_and_leaves_nothing(ssp: Path, tmp_path: Path) -> None:
    out = tmp_path / "out"
    bad = tmp_path / "broken.toml"
    bad.write_text("[flight]\nairspeed_kt = = 40\n")
    done = runner("--ssp", str(ssp), "--out", str(out), "run", "--scenario", str(bad))
    assert_one_line(done, 1, "broken.toml")
    done = runner("--ssp", str(ssp), "scenarios", "--check", str(bad))
    assert_one_line(done, 1, "broken.toml")
    assert hidden_or_any(out) == []


# --- global options before or after the subcommand ---------------------------------------------


@pytest.fixture(scope="module")
def short_run(ssp: Path, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A short flight with its figures, --out given after the subcommand; its results folder."""
    results = tmp_path_factory.mktemp("results")
    done = runner(
        "--ssp", str(ssp), "run", "cruise40-retract", "--stop", "0.5", "--out", str(results)
    )
    assert done.returncode == 0, done.stderr
    return results


def test_global_options_before_or_after_the_subcommand(
    ssp: Path, tmp_path: Path, short_run
) -> None:
    before = runner("--ssp", str(ssp), "list")
    after = runner("list", "--ssp", str(ssp))
    assert before.returncode == after.returncode == 0, after.stderr
    assert after.stdout == before.stdout and "cruise40-retract" in after.stdout
    # After the subcommand wins over before it.
    done = runner("--ssp", str(tmp_path / "none.ssp"), "list", "--ssp", str(ssp))
    assert done.returncode == 0, done.stderr
    # `run ... --out DIR` wrote there; a complete run leaves its result folder and nothing else
    # (no work folder). Before the subcommand, --out is what every other test here uses.
    assert hidden_or_any(short_run) == ["cruise40-retract"]
    assert (short_run / "cruise40-retract" / "summary.json").is_file()


# --- runs that do not complete -----------------------------------------------------------------


def _read_stderr(proc: subprocess.Popen, into: list[str]) -> None:
    while chunk := os.read(proc.stderr.fileno(), 4096):
        into.append(chunk.decode(errors="replace"))


def _stepping(err: list[str], out: Path) -> bool:
    """One flight's bar past 0 %."""
    return re.search(r"\] +[1-9][0-9]?\.\d % ", "".join(err)) is not None


def _two_flying(err: list[str], out: Path) -> bool:
    """Two flights with their FMUs unpacked (instantiated or stepping), a third one queued."""
    return len(list(out.glob(".*/work/unzipped"))) == 2


@pytest.mark.parametrize(
    ("args", "ready"),
    [
        (["cruise40-retract", "--stop", "120"], _stepping),
        (
            ["cruise40-retract", "cruise40-extend", "hover-retract-pi", "--stop", "180"]
            + ["--jobs", "2", "--no-figures"],
            _two_flying,
        ),
    ],
    ids=["one flight", "three flights in two processes"],
)
def test_ctrl_c_mid_flight_leaves_nothing(ssp: Path, tmp_path: Path, args, ready) -> None:
    out = tmp_path / "out"
    proc = subprocess.Popen(
        command("--out", str(out), "run", *args, "--progress", ssp=ssp),
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        env=ENV,
        cwd=REPO_ROOT,
        start_new_session=True,  # its own process group, as a terminal's foreground job
    )
    err: list[str] = []
    reader = threading.Thread(target=_read_stderr, args=(proc, err), daemon=True)
    reader.start()
    deadline = time.monotonic() + 300
    while not ready(err, out):
        assert proc.poll() is None, "".join(err)
        assert time.monotonic() < deadline, "the flights did not start"
        time.sleep(0.05)
    time.sleep(1.0)
    assert hidden_or_any(out) != []  # the temporary folders are there while flying
    os.killpg(proc.pid, signal.SIGINT)  # Ctrl-C: the whole group, workers and all
    proc.wait(timeout=120)
    reader.join(timeout=10)
    text = "".join(err)
    assert proc.returncode == 130, text
    assert "Traceback" not in text
    lines = text.rstrip().splitlines()
    assert lines[-1] == "error: interrupted; nothing of the unfinished work was kept", text
    # Nothing left: no result (the queued flight not started), no temporary folder.
    assert hidden_or_any(out) == []


# --- the progress bar ----------------------------------------------------------------------------


def test_progress_elapsed_time_from_one_clock() -> None:
    now = [100.0]
    bar = cli.Progress("flight", True, clock=lambda: now[0])
    now[0] = 112.5
    assert bar.line(0.5).endswith("50.0 %  12.5 s")
    now[0] = 130.0
    assert bar.line(1.0).endswith("100.0 %  30.0 s")


def test_progress_of_several_flights_advances(ssp: Path, tmp_path: Path) -> None:
    t0 = time.perf_counter()
    proc = as_process(
        *("--out", str(tmp_path), "run", "cruise40-retract", "cruise40-extend", "--stop", "0.5"),
        *("--no-figures", "--jobs", "2", "--progress"),
        ssp=ssp,
        timeout_s=600,
    )
    wall_s = time.perf_counter() - t0
    assert proc.returncode == 0, proc.stderr
    shown = [
        float(x) for x in re.findall(r"/2 scenarios +\[[#.]+\] +[\d.]+ % +([\d.]+) s", proc.stderr)
    ]
    # Redrawn at least every second while the two flights run: the elapsed time moves on, never
    # back, and never past the time the whole command took.
    assert len(shown) >= 2, proc.stderr
    assert shown == sorted(shown) and shown[-1] > shown[0]
    assert 0.0 < shown[-1] <= wall_s
    assert hidden_or_any(tmp_path) == ["cruise40-extend", "cruise40-retract"]


# --- report: a missing run, a missing figure ------------------------------------------------


def test_report_tells_a_missing_run_from_a_missing_figure(
    ssp: Path, tmp_path: Path, short_run: Path
) -> None:
    results = tmp_path / "results"
    shutil.copytree(short_run, results)
    (results / "cruise40-retract" / "heading.png").unlink()
    doc = tmp_path / "docs" / "results.md"
    done = runner("--ssp", str(ssp), "--out", str(results), "report", "--doc", str(doc))
    assert done.returncode == 0, done.stderr
    text = doc.read_text()
    missing_figure = "run cruise40-retract has no figure heading.png"
    missing_run = "no run of cruise40-extend (run `python -m spanmorph_runner run cruise40-extend`)"
    for line in (missing_figure, missing_run):
        assert line in text and f"warning: {line}" in done.stderr.splitlines()
    # The figures that are there are not called missing, nor is the run that is there.
    assert "no figure attitudes.png" not in text
    assert "no run of cruise40-retract " not in text


# --- ecos's temporary folders ----------------------------------------------------------------


def test_ecos_leaves_nothing_in_the_temporary_folder(ssp: Path, tmp_path: Path) -> None:
    pytest.importorskip("ecospy")
    tmp = tmp_path / "tmp"
    tmp.mkdir()
    out = tmp_path / "ecos.json"
    proc = subprocess.run(
        [sys.executable, "-m", "spanmorph_runner.masters", "ecos", "--ssp", str(ssp)]
        + ["--set", "cruise40-retract", "--signals", "vehicle.altitude", "--steps", "10"]
        + ["--out", str(out)],
        capture_output=True,
        text=True,
        env=dict(ENV, TMPDIR=str(tmp)),
        timeout=300,
    )
    assert proc.returncode == 0, proc.stderr
    assert len(json.loads(out.read_text())["time"]) == 10
    assert hidden_or_any(tmp) == []  # no ecos_ssp_<uuid>, nothing else
