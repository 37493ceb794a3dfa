"""FMI conventions of fmi.md beyond refusals, for every FMU in dist/: the resource-location forms
masters pass, logging that honours loggingOn and fmi2SetDebugLogging, and (actuator) any positive
communication step size."""

from __future__ import annotations

import random

import pytest
from test_actuator_cosim import RADIUS_TOL_M
from test_misuse import fmu, run_case  # noqa: F401  (fixture re-used)

from harness.analytic import Profile
from harness.fmi2 import OK, STATUS_NAMES, Fmi2Library, Instance
from harness.misuse import NO_FOLDER_FORMS

VERBOSE = "logAll"


def test_resource_location_forms_accepted(fmu, tmp_path) -> None:  # noqa: F811
    """Every form is accepted at instantiation; with the real folder, in any spelling, the FMU
    initialises and steps. Without a usable folder an FMU that needs its resources
    (harness.misuse.REQUIRED_RESOURCES) may instead fail initialisation, but only with fmi2Error
    and an error line naming the missing file; any other FMU must run."""
    r = run_case("resource_locations", fmu, tmp_path)
    assert r["survived"]
    null = [k for k, v in r["outcome"].items() if v == "fmi2Instantiate returned NULL"]
    assert not null, f"fmi2Instantiate returned NULL for {null}"
    for label, outcome in r["outcome"].items():
        if label in NO_FOLDER_FORMS and r["required"] and outcome != "ok":
            assert outcome == "init error", f"{label}: {outcome}"
            named = [m for m in r["errors"][label] if any(f in m for f in r["required"])]
            assert named, f"{label}: no error line names {r['required']}: {r['errors'][label]}"
        else:
            assert outcome == "ok", f"{label}: {outcome}; errors: {r['errors'][label]}"


def test_logging_honours_filters(fmu, tmp_path) -> None:  # noqa: F811
    r = run_case("logging_filters", fmu, tmp_path)
    for required in ["logStatusError", "logStatusWarning", "logEvents", VERBOSE]:
        assert required in r["declared"], f"LogCategories lacks {required}"
    assert r["accept_declared"] == OK, "fmi2SetDebugLogging refused the declared categories"
    assert r["accept_all"] == OK, "fmi2SetDebugLogging refused nCategories = 0"
    assert r["off"] == [], f"loggingOn = false, yet logged: {r['off'][:3]}"
    verbose_when_filtered = [x for x in r["errors_only"] if x["category"] == VERBOSE]
    assert verbose_when_filtered == [], "verbose messages logged with only errors enabled"
    verbose = [x for x in r["everything"] if x["category"] == VERBOSE]
    assert verbose, "the verbose category logged nothing over a whole run with every category on"
    assert all(x["instance_name"] == "log" for x in r["everything"])


def test_actuator_any_positive_step_size(actuator) -> None:
    """Irregular steps from 1 ms to 0.7 s (fixed seed): the radius lands on the closed form at every
    communication point (1e-12 m as in test_actuator_cosim; no rate limiting at these rates)."""
    lib = Fmi2Library(actuator.so_path)
    inst = Instance(lib, actuator.guid, actuator.resource_uri, name="steps")
    inst.initialize(0.0)
    profile = Profile()
    vr = actuator.var("rotor.radius").vr
    rng = random.Random(20150901)
    t, worst, n = 0.0, 0.0, 0
    while t < 120.0:
        h = rng.choice([1e-3, 3.7e-3, 0.01, 0.05, 0.123, 0.7])
        status = inst.do_step(t, h)
        assert status == OK, f"DoStep(t={t}, h={h}) returned {STATUS_NAMES[status]}"
        t += h
        n += 1
        worst = max(worst, abs(inst.get_real([vr])[1][0] - profile.radius_m(t)))
    inst.free()
    assert n > 500
    assert worst <= RADIUS_TOL_M, f"largest deviation {worst:.3e} m over {n} irregular steps"


@pytest.mark.parametrize("drift", [1e-15, -1e-15])
def test_actuator_accepts_drifting_communication_point(actuator, drift: float) -> None:
    """Masters that sum step sizes pass communication points off by round-off (fmi.md, 7)."""
    lib = Fmi2Library(actuator.so_path)
    inst = Instance(lib, actuator.guid, actuator.resource_uri, name="drift")
    inst.initialize(0.0)
    t = 0.0
    for _ in range(10):
        assert inst.do_step(t, 0.1) == OK
        t += 0.1  # 0.30000000000000004 and friends
    assert inst.do_step(t * (1.0 + drift), 0.1) == OK, inst.logger.messages()
    inst.free()
