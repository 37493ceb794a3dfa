"""Four instances on four threads (ctypes releases the GIL around every FMI call, so the calls
really interleave inside the FMU) give exactly the trajectories of four sequential runs:
instances share no mutable state. Exact equality: the same code on the same inputs."""

from __future__ import annotations

from harness.subproc import run_json
from harness.threads import N_STEPS, PARAMETER_SETS


def test_threaded_instances_match_sequential_runs(actuator, tmp_path) -> None:
    r = run_json("harness.threads", [str(actuator.root)], tmp_path / "out.json", timeout_s=300)
    assert not r["errors"], r["errors"]
    for i, params in enumerate(PARAMETER_SETS):
        seq, thr = r["sequential"][i], r["threaded"][i]
        assert len(seq) == len(thr) == N_STEPS
        assert thr == seq, f"thread {i} ({params}) differs from its sequential run"
    # The four runs really are different (otherwise the comparison could not catch a mix-up).
    finals = {tuple(run[-1]) for run in r["sequential"]}
    middles = {tuple(run[N_STEPS // 4]) for run in r["sequential"]}
    assert len(finals | middles) >= len(PARAMETER_SETS)
