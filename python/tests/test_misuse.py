"""Misuse of SpanActuator through raw ctypes (fmi.md, "Required of every FMU"): every refusal is a
status and a log line naming the cause, never a crash. Each case runs in its own process (see
harness/misuse.py), which then instantiates and steps a fresh instance to show it survived."""

from __future__ import annotations

import math
import re

import pytest

from harness.fmi2 import ERROR, OK, STATUS_NAMES, Fmi2Library
from harness.misuse import UNKNOWN_VR
from harness.subproc import run_json

ENV = 0x5EED  # the componentEnvironment harness.fmi2.Instance passes


def run_case(case: str, actuator, tmp_path) -> dict:
    return run_json("harness.misuse", [case, str(actuator.root)], tmp_path / "out.json")


def error_messages(result: dict) -> list[str]:
    return [r["message"] for r in result["log"] if r["status"] >= ERROR]


def assert_refused(result: dict, cause: str) -> None:
    """fmi2Error, the process survived, and an error-status log line matches `cause` (a regex)."""
    status = result["status"]
    assert status == ERROR, f"expected fmi2Error, got {STATUS_NAMES[status]}"
    assert result["survived"], "a fresh instance no longer works after the error"
    messages = error_messages(result)
    assert messages, f"no error logged; log: {result['log']}"
    assert any(re.search(cause, m, re.IGNORECASE) for m in messages), (
        f"no error message matches {cause!r}: {messages}"
    )
    for r in result["log"]:
        assert r["env"] == ENV, "logger called without the componentEnvironment"


def test_version_and_platform_without_instance(actuator) -> None:
    lib = Fmi2Library(actuator.so_path)
    assert lib.version() == "2.0"
    assert lib.types_platform() == "default"


def test_wrong_guid_gives_null(actuator, tmp_path) -> None:
    r = run_case("wrong_guid", actuator, tmp_path)
    assert r["handle_null"], "fmi2Instantiate accepted a wrong GUID"
    assert r["survived"]
    assert any(re.search(r"guid", m, re.IGNORECASE) for m in error_messages(r)), r["log"]


@pytest.mark.parametrize("case,cause", [
    ("dostep_before_init", r"DoStep"),
    ("exit_init_without_enter", r"ExitInitializationMode"),
])  # fmt: skip
def test_call_in_wrong_state(case: str, cause: str, actuator, tmp_path) -> None:
    assert_refused(run_case(case, actuator, tmp_path), cause)


def test_nan_input_refused_output_unchanged(actuator, tmp_path) -> None:
    r = run_case("nan_input", actuator, tmp_path)
    assert_refused(r, r"command\.radius|nan|finite")
    before, after = r["before"], r["after"]
    assert after["status"] == OK, "Get must still work after the refusal"
    assert after["rotor.radius"] == before["rotor.radius"]
    assert not math.isnan(after["command.radius"]), "the NaN was stored"
    assert after["command.radius"] == before["command.radius"]


def test_infinite_parameter_refused(actuator, tmp_path) -> None:
    r = run_case("inf_parameter", actuator, tmp_path)
    assert_refused(r, r"profile\.targetRadius|inf|finite")
    assert math.isfinite(r["after"]["profile.targetRadius"]), "the infinity was stored"


@pytest.mark.parametrize("case", ["step_zero", "step_negative", "step_nan"])
def test_bad_step_size_refused(case: str, actuator, tmp_path) -> None:
    assert_refused(run_case(case, actuator, tmp_path), r"step ?size|communicationStepSize|\bh\b")


def test_setting_output_refused(actuator, tmp_path) -> None:
    r = run_case("set_output", actuator, tmp_path)
    assert_refused(r, r"rotor\.radius|output")
    assert r["after"] == r["before"]


def test_setting_fixed_parameter_after_init_refused(actuator, tmp_path) -> None:
    r = run_case("set_fixed_parameter", actuator, tmp_path)
    assert_refused(r, r"profile\.targetRadius|fixed")
    assert r["after"] == r["before"]


def test_setting_tunable_parameter_after_init_allowed(actuator, tmp_path) -> None:
    r = run_case("set_tunable_parameter", actuator, tmp_path)
    assert r["status"] == OK, error_messages(r)
    assert r["after"] == 0.05


@pytest.mark.parametrize("case", ["unknown_vr_get", "unknown_vr_set"])
def test_unknown_value_reference_refused(case: str, actuator, tmp_path) -> None:
    assert_refused(run_case(case, actuator, tmp_path), str(UNKNOWN_VR))


def test_null_arrays_with_zero_count_are_fine(actuator, tmp_path) -> None:
    r = run_case("null_arrays", actuator, tmp_path)
    bad = {k: STATUS_NAMES[v] for k, v in r["statuses"].items() if v != OK}
    assert not bad, f"nvr == 0 with NULL arrays refused: {bad}"
    assert r["survived"]
