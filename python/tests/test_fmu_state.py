"""FMU state: serialized in one process, restored in a fresh instance in another, the run goes on
bit-for-bit as if never interrupted; damaged bytes are refused. The split point lies where the
rate limit is active, so the restored state must carry the actuator's memory, not just time."""

from __future__ import annotations

import pytest

from harness.fmi2 import OK, STATUS_NAMES, unpack_fmu
from harness.paths import DIST_DIR, dist_fmus
from harness.state import N_STEPS, SPLIT_STEP
from harness.subproc import run_json


@pytest.fixture(scope="module")
def saved(actuator, tmp_path_factory) -> tuple[dict, object]:
    d = tmp_path_factory.mktemp("state")
    state_file = d / "actuator.fmustate"
    result = run_json(
        "harness.state",
        ["save", str(actuator.root), "--state-file", str(state_file)],
        d / "save.json",
    )
    return result, state_file


def test_same_process_set_state_replays_exactly(saved) -> None:
    result, _ = saved
    assert len(result["uninterrupted"]) == N_STEPS - SPLIT_STEP
    assert result["replayed"] == result["uninterrupted"]


def test_restore_in_new_process_continues_bit_for_bit(saved, actuator, tmp_path) -> None:
    result, state_file = saved
    restored = run_json(
        "harness.state",
        ["restore", str(actuator.root), "--state-file", str(state_file)],
        tmp_path / "restore.json",
    )
    assert restored["restored"] == result["uninterrupted"]
    # The state is mid-manoeuvre and rate-limited: the radius is still moving after the split.
    radius = [row[0] for row in result["uninterrupted"]]
    assert radius[0] != radius[-1]


@pytest.mark.parametrize(
    "mode", ["flip-middle", "flip-last", "truncate-1", "truncate-half", "empty"]
)
def test_damaged_state_refused(mode: str, saved, actuator, tmp_path) -> None:
    _, state_file = saved
    r = run_json(
        "harness.state",
        ["refuse", str(actuator.root), "--state-file", str(state_file), "--mode", mode],
        tmp_path / "refuse.json",
    )
    assert r["deserialize"] != OK, f"damaged state ({mode}) accepted by fmi2DeSerializeFMUstate" + (
        f"; fmi2SetFMUstate then returned {STATUS_NAMES[r['set']]}" if r["set"] is not None else ""
    )
    assert any(rec["status"] >= 3 for rec in r["log"]), "refusal without an error log line"


# The same round trip for every FMU in dist/, with its start values and all its Real outputs.
GENERIC = ["--params", "{}", "--split", "100", "--steps", "200", "--all-outputs"]
FMUS = dist_fmus() or [None]


@pytest.mark.parametrize("fmu_path", FMUS, ids=lambda p: p.stem if p else "no-fmu-in-dist")
def test_every_fmu_restores_in_new_process(fmu_path, tmp_path) -> None:
    if fmu_path is None:
        pytest.fail(f"no FMU in {DIST_DIR}: run `cargo run --release --bin pack`", pytrace=False)
    root = unpack_fmu(fmu_path, tmp_path / fmu_path.stem).root
    state_file = tmp_path / "state.bin"
    args = [str(root), "--state-file", str(state_file), *GENERIC]
    saved = run_json("harness.state", ["save", *args], tmp_path / "save.json")
    restored = run_json("harness.state", ["restore", *args], tmp_path / "restore.json")
    assert saved["replayed"] == saved["uninterrupted"]
    assert restored["restored"] == saved["uninterrupted"]
    refused = run_json(
        "harness.state", ["refuse", *args, "--mode", "flip-middle"], tmp_path / "refuse.json"
    )
    assert refused["deserialize"] != OK, "a state with a flipped byte was accepted"
