"""The scenario runner as the tests drive it: its command line in this process or as its own
interpreter, and the packed closed-loop system it flies."""

from __future__ import annotations

import contextlib
import functools
import io
import os
import subprocess
from dataclasses import dataclass
from pathlib import Path

import pytest

from harness.paths import DIST_DIR, PYTHON, REPO_ROOT

PYTHON_DIR = REPO_ROOT / "python"
SSP = DIST_DIR / "SpanMorphClosedLoop.ssp"
# A child runner finds the package from the checkout and draws its figures without a display.
ENV = dict(os.environ, PYTHONPATH=str(PYTHON_DIR), MPLBACKEND="Agg")


def require_ssp(ssp: Path = SSP) -> Path:
    """`ssp`, or the test fails (not skips) saying how to pack it."""
    if not ssp.is_file():
        pytest.fail(f"{ssp} missing: run `cargo run --release --bin pack`", pytrace=False)
    return ssp


@functools.cache
def system():
    """The packed closed-loop system as the runner reads it, read once."""
    from spanmorph_runner.ssp import read_ssp

    return read_ssp(require_ssp())


@dataclass
class Done:
    returncode: int
    stdout: str
    stderr: str


def in_process(*args: str) -> Done:
    """The command line in this process (`cli.main`), its output captured (argparse's exits
    included)."""
    from spanmorph_runner import cli

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = cli.main(list(args))
        except SystemExit as e:  # argparse's usage errors
            code = e.code
    return Done(code, out.getvalue(), err.getvalue())


def command(*args: str, ssp: Path | None = SSP) -> list[str]:
    """`python -m spanmorph_runner [--ssp SSP] ARGS...`."""
    return [PYTHON, "-m", "spanmorph_runner", *(["--ssp", str(ssp)] if ssp else []), *args]


def as_process(
    *args: str, ssp: Path | None = SSP, timeout_s: float = 300.0, cwd: Path = REPO_ROOT
) -> subprocess.CompletedProcess:
    """The command line as its own interpreter (the exit code as a shell sees it), with `--ssp
    SSP` first unless `ssp` is None."""
    return subprocess.run(
        command(*args, ssp=ssp),
        capture_output=True,
        text=True,
        timeout=timeout_s,
        env=ENV,
        cwd=cwd,
    )
