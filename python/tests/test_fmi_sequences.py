"""Property-based misuse: random sequences of FMI calls with random arguments (Hypothesis),
played on every packed FMU in a child process (`harness/fmi_sequences.py`), through FMI 2.0 and
through FMI 3.0 (the `dist/fmi3/` archive; `setup` then keeps the times for
fmi3EnterInitializationMode). Whatever the order
and the arguments, the library never crashes (the child answers every sequence), every status is
one of OK, Warning, Discard, Error (never Fatal: a reset always rebuilds the model), and every
Discard or Error is explained by a log line of at least that severity while the master keeps the
error category on (`fmi2SetDebugLogging` off for it is the one way to silence it).

The sequences mix the calls of a lifetime (setup, initialisation, steps, terminate, reset), gets
and sets of every type on real and unknown value references with NaN, infinities and extremes,
the FMU state (get, set, free, serialize, deserialize of a blob with flipped bytes) and logging.
CI plays a fixed set of examples (derandomized: the same every run); `SPANMORPH_LONG=1` searches
afresh with more."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from harness.fmi2 import DISCARD, ERROR, STATUS_NAMES, WARNING, unpack_fmu
from harness.paths import TESTS_DIR, dist_fmus

LONG = os.environ.get("SPANMORPH_LONG") == "1"
# The vehicle trims at every fmi2ExitInitializationMode (a fraction of a second): fewer examples.
EXAMPLES = {"SpanMorphUH60": 25}
DEFAULT_EXAMPLES = 60
UNKNOWN_VR = 987654
ALLOWED = {0, WARNING, DISCARD, ERROR}  # fmi2OK .. fmi2Error


def _json_float(x: float) -> float | str:
    return x if math.isfinite(x) else repr(x)


class Child:
    """The player process of one FMU; restarted when a sequence kills it. With `fmi3_root` it
    plays through the FMI 3.0 archive's binary."""

    def __init__(self, root: Path, fmi3_root: Path | None = None):
        self.root = root
        self.fmi3_root = fmi3_root
        self.proc = None

    def play(self, sequence: list) -> list[dict] | None:
        if self.proc is None or self.proc.poll() is not None:
            env = dict(os.environ, PYTHONPATH=str(TESTS_DIR))
            cmd = [sys.executable, "-m", "harness.fmi_sequences", str(self.root)]
            cmd += [str(self.fmi3_root)] if self.fmi3_root else []
            self.proc = subprocess.Popen(
                cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, env=env
            )
        self.proc.stdin.write(json.dumps(sequence) + "\n")
        self.proc.stdin.flush()
        line = self.proc.stdout.readline()
        return json.loads(line) if line else None

    def close(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.stdin.close()
            self.proc.wait(timeout=60)


def sequences(fmu) -> st.SearchStrategy:
    """Call sequences for `fmu` (an UnpackedFmu): a lifetime's calls, gets and sets of its own
    and unknown value references, FMU state and logging, in any order."""
    vrs = {
        t: sorted({v.vr for v in fmu.variables.values() if v.type == t}) or [UNKNOWN_VR]
        for t in ("Real", "Integer", "Boolean")
    }
    reals = st.one_of(
        st.sampled_from([0.0, 1.0, -1.0, 1e300, -1e300, 5e-324, math.nan, math.inf, -math.inf]),
        st.floats(-1e4, 1e4),
    ).map(_json_float)
    ints = st.one_of(st.sampled_from([0, 1, -1, 2**31 - 1, -(2**31)]), st.integers(-100, 100))
    values = {"Real": reals, "Integer": ints, "Boolean": st.sampled_from([0, 1, 2, -1])}

    def refs(t):
        return st.lists(st.one_of(st.sampled_from(vrs[t]), st.just(UNKNOWN_VR)), max_size=3)

    def setter(t):
        return refs(t).flatmap(
            lambda r: st.tuples(
                st.just(f"set_{t}"),
                st.just(r),
                st.lists(values[t], min_size=len(r), max_size=len(r)),
            )
        )

    times = st.sampled_from([0.0, 0.01, 1.0, -1.0, math.nan]).map(_json_float)
    steps = st.sampled_from([0.01, 0.02, 0.0, -0.01, 1e-9, 0.1, math.nan, math.inf])
    cats = st.lists(st.sampled_from([*fmu.log_categories, "noSuchCategory"]), max_size=2)
    index = st.integers(0, 3)
    call = st.one_of(
        st.tuples(st.just("setup"), times, st.one_of(st.none(), times)),
        st.sampled_from([("enter",), ("exit",), ("terminate",), ("reset",), ("get_state",)]),
        st.tuples(st.just("step"), times, steps.map(_json_float)),
        *[setter(t) for t in vrs],
        *[st.tuples(st.just(f"get_{t}"), refs(t)) for t in vrs],
        st.tuples(st.just("set_state"), index),
        st.tuples(st.just("free_state"), index),
        st.tuples(st.just("serialize"), index),
        st.tuples(st.just("deserialize"), index, st.lists(st.integers(0, 10**6), max_size=3)),
        st.tuples(st.just("logging"), st.sampled_from([0, 1]), cats),
    ).map(list)
    # Half the sequences start as a master would (set-up and initialised), so the calls after
    # also meet the stepping states, not only the instantiated one.
    start = st.sampled_from([[], [["setup", 0.0, None], ["enter"], ["exit"]]])
    return st.tuples(start, st.lists(call, max_size=12)).map(lambda p: p[0] + p[1])


def _errors_stay_logged(call: list, status: int, on: bool) -> bool:
    """Whether the error category is on after `call` returned `status`. fmi2SetDebugLogging
    (FMI 2.0, 2.1.5): no list sets every category; with loggingOn and a list "only debug messages
    according to the categories argument shall be output" (the list replaces the enabled set);
    loggingOn false with a list switches the listed ones off."""
    if call[0] != "logging" or status != 0:
        return on
    switched, categories = bool(call[1]), call[2]
    if not categories:
        return switched
    if switched:
        return "logStatusError" in categories
    return False if "logStatusError" in categories else on


def check(replies: list[dict] | None, sequence: list) -> None:
    assert replies is not None, f"the library crashed the process: {sequence}"
    errors_logged = True
    for call, r in zip(sequence, replies, strict=True):
        status = r["status"]
        assert status in ALLOWED, f"{call} returned {STATUS_NAMES[status]}"
        if status >= DISCARD and errors_logged:
            severe = [m for s, _, m in r["log"] if s >= DISCARD]
            assert severe, f"{call} returned {STATUS_NAMES[status]} with no reason logged"
        errors_logged = _errors_stay_logged(call, status, errors_logged)


@pytest.mark.parametrize("version", ["fmi2", "fmi3"])
@pytest.mark.parametrize("fmu_path", dist_fmus(), ids=lambda p: p.stem)
def test_random_call_sequences_never_crash_and_every_refusal_is_logged(
    fmu_path: Path, version: str, tmp_path_factory: pytest.TempPathFactory
) -> None:
    fmu = unpack_fmu(fmu_path, tmp_path_factory.mktemp(fmu_path.stem))
    fmi3_root = None
    if version == "fmi3":
        fmi3_root = tmp_path_factory.mktemp(f"{fmu_path.stem}3")
        with zipfile.ZipFile(fmu_path.parent / "fmi3" / fmu_path.name) as z:
            z.extractall(fmi3_root)
    child = Child(fmu.root, fmi3_root)
    n = EXAMPLES.get(fmu.model_identifier, DEFAULT_EXAMPLES) * (4 if LONG else 1)

    @settings(
        max_examples=n,
        deadline=None,
        derandomize=not LONG,
        database=None,
        suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
    )
    @given(sequences(fmu))
    def prop(sequence: list) -> None:
        check(child.play(sequence), sequence)

    try:
        prop()
    finally:
        child.close()
