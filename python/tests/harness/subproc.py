"""Run a harness module in a child interpreter, so that a crash of the FMU or of a master is a
test failure with a reason instead of the death of pytest."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import tempfile
from pathlib import Path

from harness.paths import PYTHON, TESTS_DIR


class ChildFailed(AssertionError):
    pass


def run_module(
    module: str, args: list[str], timeout_s: float = 120.0
) -> subprocess.CompletedProcess:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(TESTS_DIR), env.get("PYTHONPATH", "")]).rstrip(
        os.pathsep
    )
    # The child's own temporary folder, removed after it: ecos unpacks every SSP into an
    # `ecos_ssp_<uuid>` folder there and leaves it.
    with tempfile.TemporaryDirectory(prefix="spanmorph-child-") as tmp:
        return subprocess.run(
            [PYTHON, "-m", module, *args],
            capture_output=True,
            text=True,
            timeout=timeout_s,
            env=dict(env, TMPDIR=tmp),
        )


def describe(proc: subprocess.CompletedProcess) -> str:
    if proc.returncode < 0:
        how = f"killed by {signal.Signals(-proc.returncode).name}"
    else:
        how = f"exit code {proc.returncode}"
    tail = "\n".join((proc.stderr or "").splitlines()[-25:])
    return f"{' '.join(proc.args[2:4])}: {how}\n--- stderr (tail) ---\n{tail}"


def run_checked(
    module: str, args: list[str], timeout_s: float = 120.0
) -> subprocess.CompletedProcess:
    proc = run_module(module, args, timeout_s)
    if proc.returncode != 0:
        raise ChildFailed(describe(proc))
    return proc


def run_json(module: str, args: list[str], out: Path, timeout_s: float = 120.0):
    """Run a module that writes its result as JSON to `out` (passed as `--out`)."""
    run_checked(module, [*args, "--out", str(out)], timeout_s)
    return json.loads(out.read_text())
