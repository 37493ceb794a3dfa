"""FMU state: serialized in one process, restored in a fresh instance in another, the run goes on
bit-for-bit as if never interrupted; damaged bytes are refused. The split point lies where the
rate limit is active, so the restored state must carry the actuator's memory, not just time."""

from __future__ import annotations

import pytest

from harness.fmi2 import OK, STATUS_NAMES
from harness.state import N_STEPS, SPLIT_STEP
from harness.subproc import run_json


@pytest.fixture(scope="module")
def saved(actuator, tmp_path_factory) -> tuple[dict, object]:
    d = tmp_path_factory.mktemp("state")
    state_file = d / "actuator.fmustate"
    result = run_json("harness.state", ["save", str(actuator.root), "--state-file",
                                        str(state_file)], d / "save.json")  # fmt: skip
    return result, state_file


def test_same_process_set_state_replays_exactly(saved) -> None:
    result, _ = saved
    assert len(result["uninterrupted"]) == N_STEPS - SPLIT_STEP
    assert result["replayed"] == result["uninterrupted"]


def test_restore_in_new_process_continues_bit_for_bit(saved, actuator, tmp_path) -> None:
    result, state_file = saved
    restored = run_json("harness.state", ["restore", str(actuator.root), "--state-file",
                                          str(state_file)], tmp_path / "restore.json")  # fmt: skip
    assert restored["restored"] == result["uninterrupted"]
    # The state is mid-manoeuvre and rate-limited: the radius is still moving after the split.
    radius = [row[0] for row in result["uninterrupted"]]
    assert radius[0] != radius[-1]


@pytest.mark.parametrize("mode", ["flip-middle", "flip-last", "truncate-1", "truncate-half",
                                  "empty"])  # fmt: skip
def test_damaged_state_refused(mode: str, saved, actuator, tmp_path) -> None:
    _, state_file = saved
    r = run_json("harness.state", ["refuse", str(actuator.root), "--state-file", str(state_file),
                                   "--mode", mode], tmp_path / "refuse.json")  # fmt: skip
    assert r["deserialize"] != OK, (
        f"damaged state ({mode}) accepted by fmi2DeSerializeFMUstate"
        + (f"; fmi2SetFMUstate then returned {STATUS_NAMES[r['set']]}" if r["set"] is not None else "")
    )
    assert any(rec["status"] >= 3 for rec in r["log"]), "refusal without an error log line"
