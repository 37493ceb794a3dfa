"""Raw-ctypes cases, one per child process (harness.misuse, harness.controller_cases).

The child side: `python -m <module> <case> <unpacked-fmu-dir> --out result.json [--arg X]` runs the
function `case_<case>` of the module on a `CaseBase` and writes its result and every logged record
as JSON. The test side: `run_case` starts that child and reads the JSON back, so that a crash of
the FMU is a test failure with a reason instead of the death of pytest.
"""

from __future__ import annotations

import argparse
import json
import re
from collections.abc import Callable
from pathlib import Path

from harness.fmi2 import ERROR, Fmi2Library, Logger, UnpackedFmu, read_unpacked
from harness.subproc import ChildFailed, describe, run_module


class CaseBase:
    """The FMU of a case, its library loaded once, one logger for every instance, the result."""

    def __init__(self, root: Path):
        self.fmu = read_unpacked(root)
        self.lib = Fmi2Library(self.fmu.so_path)
        self.logger = Logger()
        self.result: dict = {}

    def vr(self, name: str) -> int:
        return self.fmu.var(name).vr


def cases_of(namespace: dict) -> dict[str, Callable]:
    """The module's cases: every `case_<name>` function of `namespace`, by `<name>`."""
    return {name[len("case_") :]: f for name, f in namespace.items() if name.startswith("case_")}


def case_arguments(
    cases: dict[str, Callable], argv: list[str] | None, with_arg: bool = False
) -> argparse.Namespace:
    """`case`, `root`, `--out` and, `with_arg`, the case's optional `--arg`."""
    p = argparse.ArgumentParser()
    p.add_argument("case", choices=sorted(cases))
    p.add_argument("root", type=Path)
    p.add_argument("--out", type=Path, required=True)
    if with_arg:
        p.add_argument("--arg", default=None)
    return p.parse_args(argv)


def write_result(c: CaseBase, out: Path) -> None:
    """The case's result with every logged record (`log`), as JSON."""
    c.result["log"] = [r.__dict__ for r in c.logger.records]
    out.write_text(json.dumps(c.result))


def run_case(
    module: str,
    case: str,
    fmu: UnpackedFmu,
    tmp_path: Path,
    *args: str,
    skip_exit: int | None = None,
) -> dict:
    """The result of `case` of `module` run on `fmu` in a child process; the test is skipped with
    the child's message if it exits `skip_exit`, failed with its stderr on any other non-zero
    exit."""
    out = tmp_path / "out.json"
    proc = run_module(module, [case, str(fmu.root), "--out", str(out), *args])
    if skip_exit is not None and proc.returncode == skip_exit:
        import pytest

        pytest.skip(proc.stderr.strip())
    if proc.returncode != 0:
        raise ChildFailed(describe(proc))
    return json.loads(out.read_text())


def error_messages(result: dict) -> list[str]:
    """The messages logged with fmi2Error or worse."""
    return [r["message"] for r in result["log"] if r["status"] >= ERROR]


def assert_error_logged(result: dict, pattern: str) -> None:
    """An error message matches `pattern` (a regex, case ignored)."""
    messages = error_messages(result)
    assert any(re.search(pattern, m, re.IGNORECASE) for m in messages), (
        f"no error message matches {pattern!r}: {messages}"
    )
