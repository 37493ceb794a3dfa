"""The runner's argument parsing: usage errors in one line, the global options (`--ssp`, `--out`)
accepted before or after the subcommand, and number types that refuse what no flight can use."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

EXIT_USAGE = 2


class Parser(argparse.ArgumentParser):
    """argparse whose usage errors are one line (the usage itself is `--help`'s)."""

    def error(self, message: str):
        self.exit(EXIT_USAGE, f"error: {message} (`{self.prog} --help` lists the options)\n")


def add_global_options(p: argparse.ArgumentParser, ssp: Path | None, out: Path | None) -> None:
    """`--ssp` and `--out`: with their defaults on the main parser; on a subcommand's parser
    (None) without any, so that a value given before the subcommand is kept unless it is given
    again after it."""

    def default(value):
        return argparse.SUPPRESS if value is None else value

    p.add_argument(
        "--ssp",
        type=Path,
        default=default(ssp),
        help="closed-loop SSP" + (f" (default: {ssp})" if ssp else ""),
    )
    p.add_argument(
        "--out",
        type=Path,
        default=default(out),
        help="results folder" + (f" (default: {out})" if out else ""),
    )


def _number(text: str) -> float:
    """`text` as a float; one line naming it when it is not a number."""
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None


def positive_float(text: str) -> float:
    """A finite number > 0."""
    x = _number(text)
    if not (math.isfinite(x) and x > 0.0):
        raise argparse.ArgumentTypeError(f"{text!r}: must be a finite number > 0")
    return x


def positive_int(text: str) -> int:
    """A whole number >= 1."""
    try:
        n = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if n < 1:
        raise argparse.ArgumentTypeError(f"{text!r}: must be at least 1")
    return n


def finite_float(text: str) -> float:
    """A finite number (the range is the consumer's to check)."""
    x = _number(text)
    if not math.isfinite(x):
        raise argparse.ArgumentTypeError(f"{text!r}: must be a finite number")
    return x
