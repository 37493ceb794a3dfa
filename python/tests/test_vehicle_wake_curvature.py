"""`rotor.wakeCurvature` of SpanMorphUH60 through raw ctypes: off by default; on, the level trim
is the same (the wake bends only when the tip-path plane rotates) and the response to a lateral
stick step is not (the roll rate's wake gradient changes the off-axis pitch)."""

from __future__ import annotations

import pytest

from harness.fmi2 import OK, Instance, UnpackedFmu
from harness.raw import reals, started
from spanmorph_runner.units import MPS_PER_KT as KT

STICKS = ["stick.lateral", "stick.longitudinal", "stick.collective", "pedal"]


def instance(uh60: UnpackedFmu, wake_curvature: bool | None) -> Instance:
    return started(
        uh60,
        "wake",
        booleans={} if wake_curvature is None else {"rotor.wakeCurvature": wake_curvature},
        reals={"trim.airspeed": 40.0 * KT},
    )


def lateral_step(uh60: UnpackedFmu, inst: Instance) -> list[float]:
    """Body p, q (rad/s) 1 s after a 5 % right lateral stick step from the trim."""
    trim = reals(uh60, inst, [f"trim.{s}" for s in STICKS])
    sticks = [uh60.var(s).vr for s in STICKS]
    assert inst.set_real(sticks, [trim[0] + 5.0, *trim[1:]]) == OK
    for k in range(50):
        assert inst.do_step(0.02 * k, 0.02) == OK
    return reals(uh60, inst, ["body.p", "body.q"])


def test_off_by_default_and_the_switch_reaches_the_rotor(uh60) -> None:
    default, off, on = instance(uh60, None), instance(uh60, False), instance(uh60, True)
    status, [flag] = default.get("Boolean", [uh60.var("rotor.wakeCurvature").vr])
    assert status == OK and not flag
    names = [f"trim.{s}" for s in STICKS]
    d, f, n = (reals(uh60, i, names) for i in (default, off, on))
    assert d == f
    # Level trim: no rotation of the tip-path plane, no curvature; what remains is the 4/rev
    # ripple of the multi-blade flapping rates in the trim's revolution average (measured
    # below 1e-4 %).
    assert n == pytest.approx(f, abs=1e-3)
    p_off, q_off = lateral_step(uh60, off)
    p_on, q_on = lateral_step(uh60, on)
    # The step rolls right in both; the curved wake moves the pitch rate by more than the
    # 4/rev vibration's 0.003 rad/s (0.17 deg/s).
    assert p_off > 0.05 and p_on > 0.05
    assert abs(q_on - q_off) > 0.003, f"q {q_on} vs {q_off} rad/s: the switch changed nothing"
    for i in (default, off, on):
        i.free()
