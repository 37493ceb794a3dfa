"""Misuse through raw ctypes (fmi.md, "Required of every FMU"), for every FMU in dist/: each
refusal is fmi2Error and a log line naming the cause, never a crash. Each case runs in its own
process (harness/misuse.py), which afterwards instantiates and steps a fresh instance to show that
the process and the library survived. The misused variables are picked by role (first Real input,
output, fixed and tunable parameter) and must be named in the logged reason."""

from __future__ import annotations

import math
import re
from pathlib import Path

import pytest

from harness import cases
from harness.cases import assert_error_logged, error_messages
from harness.fmi2 import ERROR, OK, STATUS_NAMES, Fmi2Library, UnpackedFmu, unpack_fmu
from harness.misuse import MISSING_ROLE_EXIT, UNKNOWN_VR
from harness.paths import DIST_DIR, dist_fmus

ENV = 0x5EED  # the componentEnvironment harness.fmi2.Instance passes
FMUS = dist_fmus() or [None]
_UNPACKED: dict[Path, UnpackedFmu] = {}


@pytest.fixture(params=FMUS, ids=lambda p: p.stem if p else "no-fmu-in-dist")
def fmu(request, tmp_path_factory) -> UnpackedFmu:
    path = request.param
    if path is None:
        pytest.fail(f"no FMU in {DIST_DIR}: run `cargo run --release --bin pack`", pytrace=False)
    if path not in _UNPACKED:
        _UNPACKED[path] = unpack_fmu(path, tmp_path_factory.mktemp(path.stem))
    return _UNPACKED[path]


def run_case(case: str, fmu: UnpackedFmu, tmp_path: Path) -> dict:
    return cases.run_case("harness.misuse", case, fmu, tmp_path, skip_exit=MISSING_ROLE_EXIT)


def assert_refused(result: dict, cause: str) -> None:
    """fmi2Error, the process survived, and an error-status log line matches `cause` (a regex)."""
    status = result["status"]
    assert status == ERROR, f"expected fmi2Error, got {STATUS_NAMES[status]}"
    assert result["survived"], "a fresh instance no longer works after the error"
    assert error_messages(result), f"no error logged; log: {result['log']}"
    assert_error_logged(result, cause)
    for r in result["log"]:
        assert r["env"] == ENV, "logger called without the componentEnvironment"


def named(result: dict, role: str) -> str:
    return re.escape(result["names"][role])


def test_version_and_platform_without_instance(fmu) -> None:
    lib = Fmi2Library(fmu.so_path)
    assert lib.version() == "2.0"
    assert lib.types_platform() == "default"


def test_wrong_guid_gives_null(fmu, tmp_path) -> None:
    r = run_case("wrong_guid", fmu, tmp_path)
    assert r["handle_null"], "fmi2Instantiate accepted a wrong GUID"
    assert r["survived"]
    assert any(re.search(r"guid", m, re.IGNORECASE) for m in error_messages(r)), r["log"]


@pytest.mark.parametrize(
    "case,cause",
    [("dostep_before_init", r"DoStep"), ("exit_init_without_enter", r"ExitInitializationMode")],
)
def test_call_in_wrong_state(case: str, cause: str, fmu, tmp_path) -> None:
    assert_refused(run_case(case, fmu, tmp_path), cause)


def test_nan_input_refused_output_unchanged(fmu, tmp_path) -> None:
    r = run_case("nan_input", fmu, tmp_path)
    assert_refused(r, named(r, "input"))
    before, after = r["before"], r["after"]
    assert after["status"] == OK, "Get must still work after the refusal"
    assert after["output"] == before["output"]
    assert not math.isnan(after["input"]), "the NaN was stored"
    assert after["input"] == before["input"]


def test_infinite_parameter_refused(fmu, tmp_path) -> None:
    r = run_case("inf_parameter", fmu, tmp_path)
    assert_refused(r, named(r, "fixed"))
    assert math.isfinite(r["after"]["fixed"]), "the infinity was stored"


@pytest.mark.parametrize("case", ["step_zero", "step_negative", "step_nan"])
def test_bad_step_size_refused(case: str, fmu, tmp_path) -> None:
    assert_refused(run_case(case, fmu, tmp_path), r"step ?size|communicationStepSize|\bh\b")


def test_setting_output_refused(fmu, tmp_path) -> None:
    r = run_case("set_output", fmu, tmp_path)
    assert_refused(r, named(r, "output"))
    assert r["after"] == r["before"]


def test_setting_fixed_parameter_after_init_refused(fmu, tmp_path) -> None:
    r = run_case("set_fixed_parameter", fmu, tmp_path)
    assert_refused(r, named(r, "fixed"))
    assert r["after"] == r["before"]


def test_setting_tunable_parameter_after_init_allowed(fmu, tmp_path) -> None:
    """The positive control of the two above: a tunable parameter may change after init."""
    r = run_case("set_tunable_parameter", fmu, tmp_path)
    assert r["status"] == OK, error_messages(r)
    assert r["after"] == r["value"]


@pytest.mark.parametrize("case", ["unknown_vr_get", "unknown_vr_set"])
def test_unknown_value_reference_refused(case: str, fmu, tmp_path) -> None:
    assert_refused(run_case(case, fmu, tmp_path), str(UNKNOWN_VR))


def test_null_arrays_with_zero_count_are_fine(fmu, tmp_path) -> None:
    r = run_case("null_arrays", fmu, tmp_path)
    bad = {k: STATUS_NAMES[v] for k, v in r["statuses"].items() if v != OK}
    assert not bad, f"nvr == 0 with NULL arrays refused: {bad}"
    assert r["survived"]


def test_reset_after_error_restores_start_values(fmu, tmp_path) -> None:
    r = run_case("reset_after_error", fmu, tmp_path)
    assert r["status"] == ERROR
    assert r["reset"] == OK, f"fmi2Reset after an error returned {STATUS_NAMES[r['reset']]}"
    assert r["after_reset"] == r["fresh"]
    assert r["survived"]
