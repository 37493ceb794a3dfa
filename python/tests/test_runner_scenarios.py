"""Scenario files flown through the packed FMUs (short flights): a shipped file is its SSP set, a
pilot doublet moves the axis it is on, a radius table is followed, the bare vehicle answers a stick
step, what only the FMUs can refuse is refused before the flight, and watched discrete outputs are
recorded."""

from __future__ import annotations

import dataclasses
import functools
import math
import tempfile
from pathlib import Path

import numpy as np
import pytest

from harness.paths import REPO_ROOT
from harness.runner import system
from spanmorph_runner import cli, cosim, flight_plan, inputs, scenario_file
from spanmorph_runner.units import M_PER_FT as FT
from spanmorph_runner.units import MPS_PER_FPM as FPM

STEP_S = 0.01


@functools.cache
def variables():
    with tempfile.TemporaryDirectory() as tmp:
        return cosim.model_variables(system(), Path(tmp))


def plan_of(text: str, tmp_path: Path, name: str = "case") -> flight_plan.FlightPlan:
    tmp_path.mkdir(parents=True, exist_ok=True)
    path = tmp_path / f"{name}.toml"
    path.write_text(text)
    return flight_plan.from_file(scenario_file.load(path), system(), variables())


def fly(text: str, stop_s: float, tmp_path: Path) -> cosim.RunResult:
    return cli.fly_plan(plan_of(text, tmp_path), tmp_path / "work", stop_s, STEP_S, None)


def test_a_shipped_file_is_its_ssp_parameter_set(tmp_path: Path) -> None:
    # The same values of the same variables: the file flies exactly the set's flight.
    for name in ("cruise40-retract", "hover-retract-pi", "cruise40-extend-90s-pii"):
        sc = scenario_file.load(REPO_ROOT / "scenarios" / f"{name}.toml")
        plan = flight_plan.from_file(sc, system(), variables())
        assert plan.values == system().parameter_sets[name], name


LEVEL_40KT = """
[flight]
airspeed_kt = 40.0
"""


def test_pilot_doublet_on_vertical_speed_moves_that_axis(tmp_path: Path) -> None:
    amp = 500.0  # ft/min, 3 s up then 3 s down from t = 1 s
    run = fly(
        LEVEL_40KT
        + '[[pilot]]\naxis = "command.verticalSpeed"\nshape = "doublet"\nstart_s = 1.0\n'
        + f"amplitude_ft_per_min = {amp}\nwidth_s = 3.0\n",
        12.0,
        tmp_path,
    )
    t, g = run.time_s, run.get
    ref = g("controller.reference.verticalSpeed")
    # The controller's reference is its first-order heave filter (tau = filter.heave.tau, 2 s)
    # of the doublet: A (1 - exp(-3 / 2)) at the end of the first half, closed form. Tolerance
    # 1 %: the command is sampled at the communication points (one 0.01 s step of 3 s).
    a = amp * FPM
    assert ref[t.searchsorted(4.0)] == pytest.approx(a * (1.0 - math.exp(-1.5)), rel=0.01)
    vz = g("vehicle.groundSpeed.vertical") - g("vehicle.groundSpeed.vertical")[0]
    # The aircraft climbs then descends with it (half the commanded rate either way at least).
    assert vz.max() > 0.5 * a and vz.min() < -0.5 * a
    assert t[np.argmax(vz)] < t[np.argmin(vz)]
    # The doublet went to that command only: the other references stay at their trim (zero
    # increments), to the bit. (The aircraft's other axes do move: docs/scenarios.md gives the
    # coupling this doublet measures, 2 kt of lateral ground speed and 2.6 deg of heading.)
    for other in ("groundSpeed.longitudinal", "groundSpeed.lateral", "yawRate"):
        assert not g(f"controller.reference.{other}").any(), other


def test_radius_table_is_followed(tmp_path: Path) -> None:
    table = [(0.0, 26.8), (1.0, 26.8), (5.0, 25.8), (6.0, 25.8)]
    rows = ", ".join(f"[{a}, {b}]" for a, b in table)
    run = fly(LEVEL_40KT + f"[morph]\ntable = [{rows}]\n", 7.0, tmp_path)
    t = run.time_s
    want = inputs.table(t, [p[0] for p in table], [p[1] * FT for p in table])
    r = run.get("actuator.rotor.radius")
    # 1 ft in 4 s is 0.076 m/s, inside the actuator's rate limit (0.1 m/s): the radius is the
    # table's, at most one communication step late (0.076 m/s x 0.01 s = 0.8 mm).
    assert np.abs(r - want).max() <= 0.0762 * STEP_S + 1e-12
    assert r[-1] == pytest.approx(25.8 * FT, abs=1e-9)
    assert run.get("vehicle.rotor.radiusActual")[-1] == pytest.approx(25.8 * FT, abs=1e-9)


BARE = """
duration_s = 3.0
[flight]
airspeed_kt = 40.0
[controller]
enabled = false
"""


def test_controller_off_flight_answers_a_stick_step(tmp_path: Path) -> None:
    still = fly(BARE, 3.0, tmp_path)
    step = fly(
        BARE + '[[pilot]]\naxis = "stick.longitudinal"\nshape = "step"\nstart_s = 1.0\n'
        "amplitude_pct = 1.0\n",
        3.0,
        tmp_path / "step",
    )
    assert not any(c.component == "controller" for c in step.columns)
    t = step.time_s
    before, after = t <= 1.0, t.searchsorted(1.5)
    # At its own trim sticks the vehicle stays trimmed: 3 s of pitch rate below 0.01 deg/s.
    assert np.degrees(np.abs(still.get("vehicle.body.q")).max()) < 0.01
    # The same flight until the step, to the bit.
    assert np.array_equal(step.values[before], still.values[before])
    # +1 % is aft stick (the mixer's convention, crates/uh60/src/mixer.rs): theta1s rises at
    # once, and the nose pitches up.
    d_theta1s = step.get("vehicle.rotor.theta1s") - still.get("vehicle.rotor.theta1s")
    assert d_theta1s[t.searchsorted(1.02)] > 0.0
    assert step.get("vehicle.body.q")[after] > still.get("vehicle.body.q")[after]


def test_turbulence_without_its_component_is_refused(tmp_path: Path) -> None:
    # An SSP of one's own without the Turbulence FMU: a turbulence key is refused, naming it.
    path = tmp_path / "case.toml"
    path.write_text('[turbulence]\nlevel = "light"\n')
    sysm = system()
    bare = dataclasses.replace(
        sysm,
        components={k: v for k, v in sysm.components.items() if k != "turbulence"},
        connections=[c for c in sysm.connections if "turbulence" not in str(c)],
    )
    with pytest.raises(scenario_file.ScenarioError) as e:
        flight_plan.from_file(scenario_file.load(path), bare, variables())
    assert "case.toml: turbulence.level: " in str(e.value), str(e.value)
    assert "has no turbulence component" in str(e.value), str(e.value)


@pytest.mark.parametrize(
    ("text", "key", "reason"),
    [
        (
            '[controller.set]\n"roll.Kp" = 1.0\n',
            'controller.set."roll.Kp"',
            "the controller FMU has no variable roll.Kp (did you mean roll.kp?)",
        ),
        ('[controller.set]\n"roll.kp" = "high"\n', 'controller.set."roll.kp"', "is Real"),
        (
            '[controller.set]\n"heave.compensator" = 1\n',
            'controller.set."heave.compensator"',
            "set it with controller.heave",
        ),
        ('[controller.set]\n"heave.pi.kp" = true\n', 'controller.set."heave.pi.kp"', "is Real"),
        (
            '[controller.set]\n"body.u" = 1.0\n',
            'controller.set."body.u"',
            "is an input, not a parameter",
        ),
    ],
)
def test_what_the_fmus_refuse_is_refused_before_the_flight(
    tmp_path: Path, text: str, key: str, reason: str
) -> None:
    with pytest.raises(scenario_file.ScenarioError) as e:
        plan_of(text, tmp_path)
    assert f"case.toml: {key}: " in str(e.value) and reason in str(e.value), str(e.value)


@pytest.mark.parametrize("model, value", [("scheduled", 1), ("study-40kt", 2), ("study-hover", 3)])
def test_controller_model_sets_the_inversion_choice(tmp_path: Path, model, value) -> None:
    # The controller FMU's Integer model.inversion (docs/controller.md): 1 scheduled, 2 and 3 the
    # study's fixed 40 kt and hover models.
    plan = plan_of(f'[controller]\nmodel = "{model}"\n', tmp_path)
    assert plan.values["controller"]["model.inversion"] == value


def test_controller_model_without_its_parameter_is_refused(tmp_path: Path) -> None:
    # A controller FMU of one's own without model.inversion: the file is refused, naming the key.
    path = tmp_path / "case.toml"
    path.write_text('[controller]\nmodel = "scheduled"\n')
    fmu_vars = dict(variables())
    fmu_vars["controller"] = {
        k: v for k, v in fmu_vars["controller"].items() if k != "model.inversion"
    }
    with pytest.raises(scenario_file.ScenarioError, match="controller.model: the controller FMU"):
        flight_plan.from_file(scenario_file.load(path), system(), fmu_vars)


def test_watched_discrete_outputs_are_recorded(tmp_path: Path) -> None:
    run = cosim.fly(
        system(),
        "cruise40-retract",
        tmp_path,
        0.05,
        STEP_S,
        watch=("vehicle.trim.converged", "vehicle.trim.iterations", "controller.noSuchOutput"),
    )
    assert run.get("vehicle.trim.converged").tolist() == [1.0] * 6
    assert run.get("vehicle.trim.iterations")[0] >= 1
    assert "controller.noSuchOutput" not in run.index()
