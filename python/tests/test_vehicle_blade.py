"""`rotor.blade` of SpanMorphUH60 through raw ctypes: 1 flies the UH-60A baseline blade at its fixed
26.83 ft (the radius parameter and input are not used, and saying so is an event, not a clamp),
2 (the default) the variable-span blade; any other value is fmi2Error with a logged reason."""

from __future__ import annotations

import re

import pytest

from harness.fmi2 import ERROR, OK, Fmi2Library, Instance, UnpackedFmu
from harness.raw import reals, started
from spanmorph_runner.units import M_PER_FT as FT
from spanmorph_runner.units import MPS_PER_KT as KT

R0_M = 26.83 * FT  # GenHel's radius (uh60a_genhel_parameters.toml), exact in m


def instance(uh60: UnpackedFmu, blade: int | None, radius_ft: float) -> Instance:
    return started(
        uh60,
        "blade",
        integers={} if blade is None else {"rotor.blade": blade},
        reals={"trim.airspeed": 40.0 * KT, "trim.radius": radius_ft * FT},
    )


def test_baseline_blade_flies_its_fixed_radius(uh60) -> None:
    # 22.8 ft is a legal trim radius for the variable-span blade; the baseline blade ignores it.
    inst = instance(uh60, 1, 22.8)
    status, [clamped] = inst.get("Boolean", [uh60.var("rotor.radiusClamped").vr])
    assert status == OK and not clamped
    assert reals(uh60, inst, ["rotor.radiusActual"]) == [pytest.approx(R0_M, abs=1e-12)]
    events = [m for m in inst.logger.messages() if "rotor.blade = 1" in m]
    assert events and "not used" in events[0], inst.logger.messages()
    # A radius input does not move it either.
    assert inst.set_real([uh60.var("rotor.radius").vr], [7.0]) == OK
    for k in range(5):
        assert inst.do_step(0.02 * k, 0.02) == OK
    assert reals(uh60, inst, ["rotor.radiusActual"]) == [pytest.approx(R0_M, abs=1e-12)]
    inst.free()


def test_the_parameter_reaches_the_rotor(uh60) -> None:
    """Same trim request, the two blades: the default is the variable-span blade, and the baseline
    blade (lighter, 1.73 ft chord inboard instead of 1.85 ft) trims at other controls."""
    names = ["trim.stick.collective", "trim.stick.longitudinal", "rotor.radiusActual"]
    default = instance(uh60, None, 26.83)
    morphing = instance(uh60, 2, 26.83)
    baseline = instance(uh60, 1, 26.83)
    d, m, b = (reals(uh60, i, names) for i in (default, morphing, baseline))
    assert d == m
    assert m[2] == b[2] == pytest.approx(R0_M, abs=1e-12)
    assert abs(b[0] - m[0]) > 0.05, f"collective {b[0]} vs {m[0]} %: the blade changed nothing"
    for i in (default, morphing, baseline):
        i.free()


@pytest.mark.parametrize("bad", [0, 3, -2])
def test_a_value_that_names_no_blade_is_refused_and_logged(uh60, bad: int) -> None:
    inst = Instance(Fmi2Library(uh60.so_path), uh60.guid, uh60.resource_uri, name="bad")
    vr = uh60.var("rotor.blade").vr
    assert inst.set("Integer", [vr], [bad]) == ERROR
    errors = inst.logger.messages(ERROR)
    assert any(re.search(rf"rotor\.blade = {bad} refused", m) for m in errors), errors
    inst.free()
