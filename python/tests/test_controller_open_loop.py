"""Open loop, DynamicInversionFCS alone: a step in command.verticalSpeed moves stick.collective,
and a step in command.yawRate moves pedal, the way the vehicle's linear model says they must.

The expected direction is worked out here from the inversion model file the FMU ships (its A and
B1 matrices, read with numpy), not from the controller's code: with the controlled variables
phi, theta (relative degree 2), w and r (relative degree 1), the control matrix has rows
C_i A B1 (phi, theta) and C_i B1 (w, r), and a pseudo-command nu moves the sticks by
M^-1 nu. A climb (V_Z up) is a negative w (body z down, near-level flight:
dV_Z/dw = -cos(theta) cos(phi)), so nu = (0, 0, -1, 0) in direction; a positive yaw rate is
nu = (0, 0, 0, +1). The measurements are held at their start values, so the plant cannot answer;
the difference between a run with the command and one without it is the command's effect alone.
They are held at the model's trim state (and the trim sticks at its control trim), so that the
baseline stays near trim; 1 s and small commands keep every stick off its limits (checked).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from harness.cases import run_case
from harness.fmi2 import UnpackedFmu

STATES = ["u", "v", "w", "p", "q", "r", "phi", "theta"]
CONTROLS = ["lat", "long", "coll", "ped"]  # the vehicle linearisation's names
STICK_OF = {"coll": "stick.collective", "ped": "pedal"}


def control_matrix(fcs: UnpackedFmu) -> tuple[np.ndarray, np.ndarray]:
    """M (rows phi, theta, w, r; columns lat, long, coll, ped) and B1 of the default model."""
    model = json.loads((fcs.root / "resources" / "inversion_40kt.json").read_text())
    names = [s["name"] for s in model["states"]]
    order = [names.index(s) for s in STATES]
    a = np.array(model["a"])[np.ix_(order, order)]
    (group,) = [g for g in model["input_groups"] if g["name"] == "controls"]
    inputs = [s["name"] for s in group["inputs"]]
    b1 = np.array(group["b"])[order][:, [inputs.index(c) for c in CONTROLS]]
    i = {s: k for k, s in enumerate(STATES)}
    m = np.vstack([(a @ b1)[i["phi"]], (a @ b1)[i["theta"]], b1[i["w"]], b1[i["r"]]])
    return m, b1


TRIM_INPUTS = {"u": "body.u", "v": "body.v", "w": "body.w", "p": "body.p", "q": "body.q",
               "r": "body.r", "phi": "euler.phi", "theta": "euler.theta"}  # fmt: skip
TRIM_STICKS = {"lat": "trim.stick.lateral", "long": "trim.stick.longitudinal",
               "coll": "trim.stick.collective", "ped": "trim.pedal"}  # fmt: skip


def held_inputs(fcs: UnpackedFmu) -> dict[str, float]:
    """The model's trim state and control trim, as the FMU's input names."""
    model = json.loads((fcs.root / "resources" / "inversion_40kt.json").read_text())
    names = [s["name"] for s in model["states"]]
    held = {TRIM_INPUTS[n]: x for n, x in zip(names, model["operating_point"]["state_trim"],
                                             strict=True)}  # fmt: skip
    (group,) = [g for g in model["input_groups"] if g["name"] == "controls"]
    for s, x in zip(group["inputs"], group["trim"], strict=True):
        held[TRIM_STICKS[s["name"]]] = x
    # The default (scheduled) inversion at this airspeed and the model's radius is the 40 kt model.
    held["airspeed"] = float(
        np.sqrt(held["body.u"] ** 2 + held["body.v"] ** 2 + held["body.w"] ** 2)
    )
    return held


def run_step(fcs: UnpackedFmu, tmp_path: Path, name: str, value: float) -> dict:
    arg = json.dumps({"name": name, "value": value, "inputs": held_inputs(fcs), "steps": 100})
    return run_case("harness.controller_cases", "open_loop_step", fcs, tmp_path, "--arg", arg)


@pytest.mark.parametrize(
    ("command", "value", "nu", "control"),
    [
        ("command.verticalSpeed", 0.5, [0.0, 0.0, -1.0, 0.0], "coll"),
        ("command.verticalSpeed", -0.5, [0.0, 0.0, 1.0, 0.0], "coll"),
        ("command.yawRate", 0.02, [0.0, 0.0, 0.0, 1.0], "ped"),
        ("command.yawRate", -0.02, [0.0, 0.0, 0.0, -1.0], "ped"),
    ],
)
def test_command_moves_its_control_the_model_way(fcs, tmp_path, command, value, nu, control):
    m, _ = control_matrix(fcs)
    expected = np.linalg.solve(m, np.asarray(nu))[CONTROLS.index(control)]
    assert abs(expected) > 0.0
    r = run_step(fcs, tmp_path, command, value)
    stick = STICK_OF[control]
    moved = r["step"][stick] - r["baseline"][stick]
    for label in ("step", "baseline"):
        assert 0.0 < r[label][stick] < 100.0, f"{stick} at a limit in the {label} run: {r[label]}"
    assert np.sign(moved) == np.sign(expected), (
        f"{command} = {value}: {stick} moved by {moved:+.4f} %, the model says {expected:+.3g} "
        "per unit pseudo-command"
    )


def test_climb_means_more_collective(fcs) -> None:
    """The physical reading of the model, independent of the inversion: in the shipped model
    more collective accelerates the body downward-negative (Z_coll < 0: it lifts), and the
    inversion's collective column is dominated by it, so a climb command must raise the
    collective. Checked on the model so the sign test above cannot pass on a flipped file."""
    m, b1 = control_matrix(fcs)
    assert b1[STATES.index("w"), CONTROLS.index("coll")] < 0.0
    climb = np.linalg.solve(m, np.array([0.0, 0.0, -1.0, 0.0]))
    assert climb[CONTROLS.index("coll")] > 0.0
