"""Results that appear whole or not at all: a run writes into a hidden temporary folder beside
its destination (the same filesystem, so that moving it into place is one rename) and the folder
goes away whatever happens (success, a refusal, an exception, Ctrl-C); worker processes that
Ctrl-C interrupts only while they work."""

from __future__ import annotations

import shutil
import signal
import tempfile
from collections.abc import Iterator
from concurrent.futures import ProcessPoolExecutor
from contextlib import contextmanager
from pathlib import Path


class OutError(OSError):
    """A results folder that cannot be written."""


def writable_dir(path: Path, flag: str = "--out") -> Path:
    """`path`, created if missing, after a probe that it takes files (before any work is done)."""
    try:
        path.mkdir(parents=True, exist_ok=True)
        with tempfile.TemporaryFile(dir=path):
            pass
    except OSError as e:
        raise OutError(f"{flag} {path}: not a writable folder ({e.strerror or e})") from e
    return path


@contextmanager
def staging(out_root: Path, name: str) -> Iterator[tuple[Path, Path]]:
    """(work, stage): a scratch folder for the FMUs and the folder the result is written into,
    both inside one hidden temporary folder of `out_root` that is removed on leaving."""
    with tempfile.TemporaryDirectory(dir=out_root, prefix=f".{name}-") as tmp:
        work, stage = Path(tmp) / "work", Path(tmp) / "result"
        work.mkdir()
        stage.mkdir()
        yield work, stage


def publish(stage: Path, out: Path) -> Path:
    """Moves the complete result `stage` to `out`, replacing an earlier one: the old folder is
    renamed aside first, so `out` is never a mix of the two."""
    old = stage.with_name("replaced")
    if out.exists():
        out.rename(old)
    stage.rename(out)
    shutil.rmtree(old, ignore_errors=True)
    return out


def remove_stale(out: Path) -> None:
    """Removes an earlier result of a run that did not complete (nothing stale looks like it)."""
    shutil.rmtree(out, ignore_errors=True)


_busy = False
_interrupted = False


def _interrupt_only_when_busy(signum, frame) -> None:
    global _interrupted
    _interrupted = True
    if _busy:
        raise KeyboardInterrupt


def _worker_init() -> None:
    # Ctrl-C reaches every process of the terminal's group: a working worker stops its job, which
    # cleans up as it unwinds; an idle one only remembers it; neither starts another job (those
    # the pool had already queued to it are refused).
    signal.signal(signal.SIGINT, _interrupt_only_when_busy)


def _call(fn, *args, **kwargs):
    global _busy
    if _interrupted:
        raise KeyboardInterrupt
    _busy = True
    try:
        return fn(*args, **kwargs)
    finally:
        _busy = False


class WorkerPool(ProcessPoolExecutor):
    """A process pool whose jobs stop on Ctrl-C and whose idle workers stay quiet; leaving it on
    an exception (Ctrl-C among them) cancels the jobs not yet started."""

    def __init__(self, jobs: int):
        super().__init__(max_workers=jobs, initializer=_worker_init)

    def submit(self, fn, /, *args, **kwargs):
        return super().submit(_call, fn, *args, **kwargs)

    def __exit__(self, exc_type, exc, tb):
        self.shutdown(wait=True, cancel_futures=exc_type is not None)
        return False
