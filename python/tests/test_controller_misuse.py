"""DynamicInversionFCS refuses what it cannot run with: fmi2Error and a log line naming the
cause, never a crash (each case in its own process, harness.controller_cases). The generic
misuse cases (tests/test_misuse.py) cover the first Real input and fixed parameter of every
FMU; these are the controller's own: its pilot commands, its Integer structure parameter and its
model file."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import pytest

from harness import cases
from harness.cases import assert_error_logged, error_messages
from harness.fmi2 import ERROR, OK, STATUS_NAMES, UnpackedFmu


def run_case(case: str, fcs: UnpackedFmu, tmp_path: Path, arg: str | None = None) -> dict:
    args = ["--arg", arg] if arg is not None else []
    return cases.run_case("harness.controller_cases", case, fcs, tmp_path, *args)


@pytest.mark.parametrize("name", ["command.verticalSpeed", "command.yawRate"])
def test_nan_command_refused_state_untouched(fcs, tmp_path, name: str) -> None:
    r = run_case("nan_command", fcs, tmp_path, name)
    assert r["status"] == ERROR, f"expected fmi2Error, got {STATUS_NAMES[r['status']]}"
    assert_error_logged(r, re.escape(name))
    assert not math.isnan(r["after"]) and r["after"] == r["before"], "the NaN was stored"
    # Untouched: every output (sticks, references, errors, pseudo-commands) equals that of a
    # twin that never saw the NaN (same inputs, same steps, same code: bit-for-bit).
    assert r["outputs_after_refusal"] == r["twin_outputs"]


def test_fixed_parameter_after_init_refused(fcs, tmp_path) -> None:
    r = run_case("fixed_after_init", fcs, tmp_path)
    assert r["status"] == ERROR, f"expected fmi2Error, got {STATUS_NAMES[r['status']]}"
    assert_error_logged(r, r"heave\.compensator")
    assert r["after"] == r["before"] == 2, "the fixed parameter changed after initialisation"


def test_heave_compensator_3_refused(fcs, tmp_path) -> None:
    r = run_case("heave_compensator_3", fcs, tmp_path)
    assert r["status"] == ERROR, (
        f"heave.compensator = 3 accepted: set {STATUS_NAMES[r['set_status']]}, "
        f"initialisation {[STATUS_NAMES[s] for s in r['init_statuses']]}"
    )
    assert_error_logged(r, r"heave\.compensator|compensator.*3|\b3\b")


@pytest.mark.parametrize(
    "file",
    ["no_such_model.json", "/nonexistent/dir/inversion_40kt.json"],
    ids=["relative", "absolute"],
)
def test_missing_model_file_gives_error_naming_it(fcs, tmp_path, file: str) -> None:
    r = run_case("model_file", fcs, tmp_path, file)
    assert r["set_status"] == OK, "model.file may be set before initialisation"
    assert r["status"] == ERROR, f"expected fmi2Error, got {STATUS_NAMES[r['status']]}"
    assert_error_logged(r, re.escape(file))


def test_wrong_model_file_gives_error_naming_it(fcs, tmp_path) -> None:
    """A JSON file that is not a consistent 8-state reduced model (the default with its last
    state dropped from the state list and A) and a file that is not JSON at all."""
    good = json.loads((fcs.root / "resources" / "inversion_40kt.json").read_text())
    bad = dict(good, states=good["states"][:7], a=[row[:7] for row in good["a"][:7]])
    wrong_shape = tmp_path / "seven_states.json"
    wrong_shape.write_text(json.dumps(bad))
    not_json = tmp_path / "not_json.json"
    not_json.write_text("this is not a linear model")
    for path in [wrong_shape, not_json]:
        r = run_case("model_file", fcs, tmp_path, str(path))
        assert r["status"] == ERROR, f"{path.name}: expected fmi2Error"
        assert_error_logged(r, re.escape(str(path)))


def test_own_model_file_accepted(fcs, tmp_path) -> None:
    """The positive control: a copy of the default model, given by absolute path, runs."""
    copy = tmp_path / "my_model.json"
    copy.write_text((fcs.root / "resources" / "inversion_40kt.json").read_text())
    r = run_case("model_file", fcs, tmp_path, str(copy))
    assert r["status"] == OK, error_messages(r)
    hover = run_case("model_file", fcs, tmp_path, "inversion_hover.json")
    assert hover["status"] == OK, error_messages(hover)
