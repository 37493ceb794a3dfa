"""Modules loaded on first use (`importlib.util.LazyLoader`, the recipe of the importlib docs), so
that the command line answers `--help` or a bad argument without importing matplotlib, scipy or
dask: a subcommand pays only for what it runs."""

from __future__ import annotations

import importlib.util
import sys
from types import ModuleType


def lazy_import(name: str) -> ModuleType:
    """`name` as a module object whose code runs at its first attribute access (at once if it is
    imported already)."""
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.find_spec(name)
    if spec is None or spec.loader is None:
        raise ModuleNotFoundError(f"no module named {name!r}", name=name)
    loader = importlib.util.LazyLoader(spec.loader)
    spec.loader = loader
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    loader.exec_module(module)
    return module
