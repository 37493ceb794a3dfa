"""`python -m spanmorph_runner campaign`: a 6-flight campaign on a LocalCluster of two worker
processes, one of its flights untrimmable (a row with the FMU's reason); a scheduler and two
`dask worker` processes over loopback through `--scheduler`; a resumed campaign flies only the
new flights; a worker killed mid-flight is a row and the campaign finishes; a flight past its time
limit is a row; bad campaign files are refused before any flight, one line per problem.

Flights are 6 s (the morph from 1 s to 5 s) so that each costs about a second; the campaign's own
start (the cluster, the workers' imports) is most of each test's time."""

from __future__ import annotations

import hashlib
import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import polars as pl
import pytest

from harness.paths import REPO_ROOT
from harness.runner import ENV, SSP, as_process, command, in_process, require_ssp
from spanmorph_runner import cli, scenario_file
from spanmorph_runner.campaign import definition, task

TIMEOUT_S = 300

BASE = """\
duration_s = 6.0
[flight]
altitude_ft = 200.0
[morph]
from_ft = 31.5
to_ft = 30.5
start_s = 1.0
duration_s = 4.0
"""
# 20 s flights (seconds each), for the tests that stop a campaign while it flies.
BASE_20S = BASE.replace("duration_s = 6.0", "duration_s = 20.0")
# 140 kt with the rotor at 31.5 ft: full throttle cannot supply the power at either weight (the
# vehicle refuses its trim; the acceptance grid of docs/results.md finds no trim at 31.5 ft and
# 140 kt at 16,000 to 20,000 lb); the other four trim and fly.
SIX = """\
[campaign]
name = "six"
base = "base.toml"
[sweep]
"flight.airspeed_kt" = [60, 100, 140]
"flight.gross_weight_lb" = [16000, 18300]
"""
FOUR = """\
[campaign]
name = "four"
base = "base.toml"
[sweep]
"flight.airspeed_kt" = [30, 50]
[random]
n = 2
seed = 3
"flight.gross_weight_lb" = { uniform = [16000, 19000] }
"""


def write_campaign(folder: Path, text: str, name: str = "campaign.toml") -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "base.toml").write_text(BASE)
    path = folder / name
    path.write_text(text)
    return path


def campaign(*args: str, wait: bool = True):
    require_ssp()
    cmd = command("campaign", *args)
    if not wait:
        # SIGINT as a terminal's Ctrl-C delivers it, even under a shell that started this
        # suite in the background (which ignores it).
        return subprocess.Popen(
            cmd,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
            env=ENV,
            cwd=REPO_ROOT,
            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
        )
    return as_process("campaign", *args, timeout_s=TIMEOUT_S)


def rows(out: Path) -> pl.DataFrame:
    return pl.read_parquet(out / "runs.parquet").sort("index")


# --- a LocalCluster of two workers --------------------------------------------------------------


@pytest.fixture(scope="module")
def six(tmp_path_factory):
    folder = tmp_path_factory.mktemp("six")
    path = write_campaign(folder, SIX)
    out = str(folder / "out")
    proc = campaign(str(path), "--workers", "2", "--out", out, "--dashboard", ":0", "--signals")
    return path, folder / "out", proc


def test_six_flights_on_two_local_workers_are_six_rows(six) -> None:
    path, out, proc = six
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr
    assert "dashboard: http://" in proc.stderr
    assert "six: 6 flights, 0 already in" in proc.stderr
    df = rows(out)
    # The Cartesian product, in the file's order, each once.
    got = list(zip(df["flight.airspeed_kt"], df["flight.gross_weight_lb"], strict=True))
    assert got == [(v, w) for v in (60.0, 100.0, 140.0) for w in (16000.0, 18300.0)]
    assert df["run_id"].n_unique() == 6 and df["index"].to_list() == list(range(6))
    assert df["worker"].n_unique() == 2, df["worker"]  # both workers flew
    ok = df.filter(pl.col("status") == "ok")
    assert ok.height == 4, df.select("status", "reason")
    for column in task.METRICS:
        assert all(math.isfinite(x) for x in ok[column]), column
    # The whole flight was flown (6 s at 0.01 s: the last communication point is 6.0 s).
    assert ok["flown_s"].to_list() == pytest.approx([6.0] * 4, abs=1e-9)
    assert (out / "altitude_loss_carpet.png").stat().st_size > 10_000


def test_an_untrimmable_flight_is_a_failed_row_with_the_fmus_reason(six) -> None:
    _, out, proc = six
    bad = rows(out).filter(pl.col("status") != "ok")
    assert bad["flight.airspeed_kt"].to_list() == [140.0, 140.0]
    for r in bad.iter_rows(named=True):
        assert r["status"] == "failed"
        assert "fmi2ExitInitializationMode: no trim at 140.0 kt" in r["reason"], r["reason"]
        assert "the engines at full throttle give" in r["reason"], r["reason"]
        assert r["max_altitude_loss_ft"] is None
    assert "4 ok, 0 departed, 2 failed" in proc.stdout


def test_a_row_holds_the_numbers_of_a_direct_run_of_the_same_flight(six, tmp_path) -> None:
    # The campaign flies the base file with the swept keys set as `run --set` does: the same
    # flight, so the same numbers, exactly (the FMUs are deterministic).
    path, out, _ = six
    r = rows(out).row(1, named=True)
    s = cli.run_one(
        SSP,
        str(path.parent / "base.toml"),
        tmp_path,
        make_figures=False,
        overrides={"flight.airspeed_kt": 60.0, "flight.gross_weight_lb": 18300.0},
    )
    assert (r["flight.airspeed_kt"], r["flight.gross_weight_lb"]) == (60.0, 18300.0)
    assert r["max_altitude_loss_ft"] == s["max_altitude_loss_ft"]
    assert r["final_altitude_error_ft"] == s["final_altitude_error_ft"]
    assert r["worst_heading_error_deg"] == s["worst_heading_error_deg"]
    assert r["worst_rotor_speed_pct"] == s["rpm_excursion"]["max_abs_percent"]
    # --signals: the flight's signals file holds run's signals.parquet, every column to the bit.
    signals = pl.read_parquet(out / "signals" / f"{r['run_id']}.parquet")
    direct = pl.read_parquet(tmp_path / s["scenario"] / "signals.parquet")
    assert signals.columns == direct.columns
    assert np.array_equal(signals.to_numpy(), direct.to_numpy())


def test_signals_are_written_for_the_flights_flown_only(six) -> None:
    _, out, _ = six
    df = rows(out)
    flown = set(df.filter(pl.col("status") == "ok")["run_id"])
    assert {p.stem for p in (out / "signals").glob("*.parquet")} == flown  # not the 140 kt ones
    assert not list((out / "signals").glob("*.part"))


# --- a scheduler and two workers over loopback --------------------------------------------------


@pytest.fixture(scope="module")
def loopback(tmp_path_factory):
    """`dask scheduler` and two `dask worker` processes (one thread each) on 127.0.0.1, with the
    scheduler setting a campaign needs (docs/campaigns.md)."""
    folder = tmp_path_factory.mktemp("cluster")
    info = folder / "scheduler.json"
    env = dict(
        ENV,
        DASK_DISTRIBUTED__SCHEDULER__ALLOWED_FAILURES="0",
    )
    dask = [sys.executable, "-m", "distributed.cli.dask_scheduler"]
    logs = [open(folder / f"{n}.log", "w") for n in ("scheduler", "worker0", "worker1")]  # noqa: SIM115
    procs = [
        subprocess.Popen(
            [*dask, "--host", "127.0.0.1", "--port", "0", "--dashboard-address", ":0"]
            + ["--scheduler-file", str(info)],
            env=env,
            stdout=logs[0],
            stderr=subprocess.STDOUT,
        )
    ]
    try:
        deadline = time.monotonic() + 120
        while not info.is_file() and time.monotonic() < deadline:
            time.sleep(0.2)
        address = json.loads(info.read_text())["address"]
        for log in logs[1:]:
            worker = [sys.executable, "-m", "distributed.cli.dask_worker", address]
            procs.append(
                subprocess.Popen(
                    [
                        *worker,
                        "--nthreads",
                        "1",
                        "--host",
                        "127.0.0.1",
                        "--dashboard-address",
                        ":0",
                    ],
                    env=env,
                    stdout=log,
                    stderr=subprocess.STDOUT,
                )
            )
        yield address, procs[1:]
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in reversed(procs):
            try:
                p.wait(30)
            except subprocess.TimeoutExpired:
                p.kill()
        for log in logs:
            log.close()


@pytest.fixture(scope="module")
def interrupted(loopback, tmp_path_factory):
    """FOUR through the loopback scheduler, stopped by SIGINT (a terminal's Ctrl-C) at its first
    row; then run again with a third airspeed (six flights) to its end, then once more."""
    address, _ = loopback
    folder = tmp_path_factory.mktemp("interrupted")
    out = folder / "out"
    path = write_campaign(folder, FOUR)
    # 20 s flights (seconds each): the two workers' first flights end together, and the signal
    # lands well before the second pair ends. With 6 s flights (a fraction of a second each) a
    # loaded machine could finish all four before the signal arrived.
    (folder / "base.toml").write_text(BASE_20S)
    args = (str(path), "--scheduler", address, "--out", str(out))
    proc = campaign(*args, "--no-figures", wait=False)
    try:
        deadline = time.monotonic() + 120
        while not (out / "runs.parquet").is_file() and time.monotonic() < deadline:
            time.sleep(0.05)
        proc.send_signal(signal.SIGINT)
        _, stderr = proc.communicate(timeout=TIMEOUT_S)
    finally:
        if proc.poll() is None:
            proc.kill()
    first = (proc.returncode, stderr, rows(out))
    path.write_text(FOUR.replace("[30, 50]", "[30, 50, 40]"))
    resumed = campaign(*args)
    again = campaign(*args, "--no-figures")
    return out, first, resumed, again


def test_ctrl_c_leaves_a_complete_runs_parquet(interrupted) -> None:
    _, (code, stderr, first), _, _ = interrupted
    assert code == 130, (code, stderr, first.height)
    assert "interrupted: " in stderr and "Traceback" not in stderr
    assert 1 <= first.height < 4 and (first["status"] == "ok").all()


def test_a_campaign_through_a_scheduler_on_loopback(interrupted) -> None:
    out, _, proc, _ = interrupted
    assert proc.returncode == 0, proc.stderr
    df = rows(out)
    assert df.height == 6 and (df["status"] == "ok").all(), df.select("status", "reason")
    assert df["worker"].n_unique() == 2  # both `dask worker` processes flew
    assert df["flight.airspeed_kt"].to_list() == [30.0] * 2 + [50.0] * 2 + [40.0] * 2
    w = df["flight.gross_weight_lb"]
    assert w.n_unique() == 6 and w.min() >= 16000.0 and w.max() <= 19000.0
    assert (out / "monte_carlo.png").is_file()
    assert (out / "altitude_loss.png").is_file()


def test_a_resumed_campaign_flies_only_the_flights_not_yet_in_runs_parquet(interrupted) -> None:
    out, (_, _, first), resumed, again = interrupted
    # The flights flown before the interruption are skipped by run id; the rest of the four and
    # the two of the new airspeed are flown.
    assert f"four: 6 flights, {first.height} already in" in resumed.stderr
    assert f"{6 - first.height} to fly" in resumed.stderr
    done = rows(out)
    assert done["run_id"].n_unique() == 6
    kept = done.filter(pl.col("run_id").is_in(first["run_id"].to_list()))
    assert kept.sort("run_id")["wall_s"].to_list() == first.sort("run_id")["wall_s"].to_list()
    # Run again unchanged: nothing to fly (no cluster needed).
    assert again.returncode == 0, again.stderr
    assert "6 already in" in again.stderr and "0 to fly" in again.stderr


def test_a_worker_killed_mid_flight_is_a_row_and_the_campaign_finishes(loopback, tmp_path) -> None:
    from distributed import Client

    address, _ = loopback
    path = write_campaign(tmp_path, FOUR)
    # 20 s flights (seconds each): the kill lands well inside a flight.
    (tmp_path / "base.toml").write_text(BASE_20S)
    args = (str(path), "--scheduler", address, "--out", str(tmp_path / "out"), "--no-figures")
    with Client(address, timeout="30s") as watcher:
        proc = campaign(*args, wait=False)
        try:
            # The first worker the scheduler says is flying a flight of this campaign is killed
            # (its process, as an out-of-memory kill or a crash would end it).
            deadline = time.monotonic() + 120
            flying = []
            while not flying and time.monotonic() < deadline:
                flying = [w for w, keys in watcher.processing().items() if keys]
                time.sleep(0.05)
            pid = watcher.run(os.getpid, workers=flying[:1])[flying[0]]
            os.kill(pid, signal.SIGKILL)
            _, stderr = proc.communicate(timeout=TIMEOUT_S)
        finally:
            if proc.poll() is None:
                proc.kill()
    assert proc.returncode == 0, stderr
    df = rows(tmp_path / "out")
    assert df.height == 4
    died = df.filter(pl.col("reason").str.contains("worker flying it died"))
    assert died.height == 1 and died["status"].to_list() == ["failed"], df.select("reason")
    assert flying[0] in died["reason"][0]  # the reason names the worker that died
    assert (df["status"] == "ok").sum() == 3


# --- in this process ----------------------------------------------------------------------------


def test_a_flight_past_its_time_limit_is_a_failed_row(tmp_path) -> None:
    require_ssp()
    (tmp_path / "base.toml").write_text(BASE)
    sc = scenario_file.load(tmp_path / "base.toml")
    data = SSP.read_bytes()
    sha = hashlib.sha256(data).hexdigest()
    task.SspOnWorkers(data, sha).setup()  # what the campaign's worker plugin does
    row = task.fly(sha, "limit", sc, 6.0, 0.01, 1e-3)
    assert row["status"] == "failed" and row["reason"].startswith("timed out: 0.001 s"), row
    assert row["max_altitude_loss_ft"] is None


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        (
            SIX.replace('"flight.airspeed_kt"', '"flight.airspeed_kts"'),
            "[sweep] flight.airspeed_kts: unknown key (did you mean flight.airspeed_kt?)",
        ),
        (SIX.replace("[60, 100, 140]", "[60, 300]"), "300 is out of range 0 to 140"),
        (
            SIX.replace("[60, 100, 140]", "[]"),
            "[sweep] flight.airspeed_kt: [] is not a non-empty list",
        ),
        (
            '[campaign]\nbase = "base.toml"\n[sweep]\n',
            "[sweep]: empty sweep: give each key to sweep a list of values",
        ),
        (
            FOUR.replace("{ uniform = [16000, 19000] }", "{ normal = [17000, 500] }"),
            "[random] flight.gross_weight_lb: {'normal': [17000, 500]}: a distribution is",
        ),
        (
            FOUR.replace("[16000, 19000]", "[16000, 25000]"),
            "[random] flight.gross_weight_lb = 25000.0: 25000 is out of range 14,000 to 22,000",
        ),
        (FOUR.replace("[16000, 19000]", "[19000, 16000]"), "must be [a, b], two finite numbers"),
        (
            FOUR.replace('"flight.gross', '"flight.airspeed_kt" = "integer"\n"flight.gross'),
            "also in [sweep]",
        ),
        (FOUR.replace("n = 2", "n = 0"), "[random] n: 0 is not a whole number >= 1"),
        (SIX.replace('base = "base.toml"', 'base = "nowhere"'), "[campaign] base: 'nowhere'"),
        (SIX.replace('name = "six"', 'nme = "six"'), "[campaign] nme: unknown key (did you mean"),
        (SIX + "[swep]\n", "[swep]: unknown table (did you mean [sweep]?)"),
        (
            SIX.replace('"flight.gross_weight_lb" = [16000, 18300]', '"morph.duration_s" = [4, 9]'),
            "[sweep] morph.duration_s = 9: the morph ends at t = 10 s, past the end of the flight",
        ),
        (
            FOUR.replace("{ uniform = [16000, 19000] }", '"integer"'),
            '"integer" draws a whole-number key',
        ),
    ],
)
def test_a_bad_campaign_file_is_refused_before_any_flight(tmp_path, text, expected) -> None:
    require_ssp()
    path = write_campaign(tmp_path, text)
    out = tmp_path / "out"
    proc = in_process("--ssp", str(SSP), "campaign", str(path), "--out", str(out))
    assert proc.returncode == 1, proc
    lines = proc.stderr.strip().splitlines()
    assert all(line.startswith(f"error: {path}: ") for line in lines), proc.stderr
    assert any(expected in line for line in lines), proc.stderr
    assert not out.exists()  # nothing written


def test_the_run_id_is_the_resolved_scenario_not_how_it_was_written(tmp_path) -> None:
    # 40 written as an integer in a sweep and 40.0 in the base file are one flight; a flight that
    # differs in one key, or in its stop time, is another.
    (tmp_path / "base.toml").write_text(BASE.replace("altitude_ft = 200.0", "airspeed_kt = 40.0"))
    sc = scenario_file.load(tmp_path / "base.toml")
    swept = scenario_file.load(tmp_path / "base.toml", {"flight.airspeed_kt": 40})
    other = scenario_file.load(tmp_path / "base.toml", {"flight.airspeed_kt": 41})
    assert definition.run_id(sc, 6.0, 0.01) == definition.run_id(swept, 6.0, 0.01)
    assert definition.run_id(sc, 6.0, 0.01) != definition.run_id(other, 6.0, 0.01)
    assert definition.run_id(sc, 6.0, 0.01) != definition.run_id(sc, 5.0, 0.01)


def test_the_example_campaign_reads_into_its_sixteen_flights(tmp_path) -> None:
    require_ssp()
    from spanmorph_runner.ssp import read_ssp

    camp = definition.load(REPO_ROOT / "campaigns" / "rate-by-speed.toml", read_ssp(SSP), tmp_path)
    assert len(camp.flights) == 16 and camp.duplicates == 0
    assert camp.varied == ("flight.airspeed_kt", "morph.duration_s", "flight.gross_weight_lb")
    first = camp.flights[0]
    assert first.stop_s == 180.0 and first.scenario.morph.to_ft == 22.8  # cruise40-retract's
    weights = [f.inputs["flight.gross_weight_lb"] for f in camp.flights]
    assert all(16000.0 <= w <= 20000.0 for w in weights) and len(set(weights)) == 16
