"""An FMI 3.0 Co-Simulation instance through ctypes, with the method names of `harness.fmi2`'s
`Instance` (so that a test can play the same calls through either version): the FMI 3.0 binary
of a `dist/fmi3/` archive, its `logMessage` records, typed get / set by the FMI 2.0 type names
(Real is fmi3Float64, Integer fmi3Int32), the FMU state (the calls alike in both versions are
`harness.fmi2.CallsAlike`'s)."""

from __future__ import annotations

import ctypes
from ctypes import (
    CFUNCTYPE,
    POINTER,
    c_bool,
    c_char_p,
    c_double,
    c_int,
    c_int32,
    c_size_t,
    c_uint32,
    c_void_p,
)
from dataclasses import dataclass
from pathlib import Path

from harness.fmi2 import CallsAlike, RecordLog

LOG_TYPE = CFUNCTYPE(None, c_void_p, c_int, c_char_p, c_char_p)
C_TYPES = {"Real": c_double, "Integer": c_int32, "Boolean": c_bool}
FMI3_NAMES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}


@dataclass
class LogRecord:
    status: int
    category: str
    message: str


@dataclass
class Logger(RecordLog):
    """Collects every message the FMU logs (`LogRecord`s); thread-safe."""

    def __post_init__(self) -> None:
        def callback(env, status, category, message):
            record = LogRecord(
                status, (category or b"").decode(errors="replace"),
                (message or b"").decode(errors="replace"),
            )  # fmt: skip
            self.append(record)

        self.c_callback = LOG_TYPE(callback)


def _proto(lib, name, *argtypes, restype=c_int) -> None:
    f = getattr(lib, name)
    f.restype = restype
    f.argtypes = list(argtypes)


def load(so_path: Path) -> ctypes.CDLL:
    """The FMI 3.0 binary with the prototypes of the functions this harness calls."""
    lib = ctypes.CDLL(str(so_path))
    vp, vrs = c_void_p, POINTER(c_uint32)
    _proto(lib, "fmi3InstantiateCoSimulation", c_char_p, c_char_p, c_char_p, c_bool, c_bool,
           c_bool, c_bool, vrs, c_size_t, vp, LOG_TYPE, vp, restype=vp)  # fmt: skip
    _proto(lib, "fmi3FreeInstance", vp, restype=None)
    _proto(lib, "fmi3EnterInitializationMode", vp, c_bool, c_double, c_double, c_bool, c_double)
    for name in ("fmi3ExitInitializationMode", "fmi3Terminate", "fmi3Reset"):
        _proto(lib, name, vp)
    _proto(lib, "fmi3SetDebugLogging", vp, c_bool, c_size_t, POINTER(c_char_p))
    bp = POINTER(c_bool)
    _proto(lib, "fmi3DoStep", vp, c_double, c_double, c_bool, bp, bp, bp, POINTER(c_double))
    for ty, c in C_TYPES.items():
        _proto(lib, f"fmi3Get{FMI3_NAMES[ty]}", vp, vrs, c_size_t, POINTER(c), c_size_t)
        _proto(lib, f"fmi3Set{FMI3_NAMES[ty]}", vp, vrs, c_size_t, POINTER(c), c_size_t)
    _proto(lib, "fmi3GetFMUState", vp, POINTER(vp))
    _proto(lib, "fmi3SetFMUState", vp, vp)
    _proto(lib, "fmi3FreeFMUState", vp, POINTER(vp))
    _proto(lib, "fmi3SerializedFMUStateSize", vp, vp, POINTER(c_size_t))
    _proto(lib, "fmi3SerializeFMUState", vp, vp, vp, c_size_t)
    _proto(lib, "fmi3DeserializeFMUState", vp, vp, c_size_t, POINTER(vp))
    return lib


class Instance(CallsAlike):
    """One fmi3Instance. `setup` keeps the start and stop times for the next
    `enter_init` (FMI 3.0 passes them to fmi3EnterInitializationMode) and returns fmi3OK."""

    PREFIX, FMU_STATE, DESERIALIZE = "fmi3", "FMUState", "Deserialize"

    def __init__(self, lib: ctypes.CDLL, token: str, resource_path: str | None, name: str):
        self.lib = self.c = lib
        self.logger = Logger()
        self.start_s, self.stop_s = 0.0, None
        self.handle = lib.fmi3InstantiateCoSimulation(
            name.encode(), token.encode(),
            resource_path.encode() if resource_path is not None else None,
            False, True, False, False, None, 0, None, self.logger.c_callback, None,
        )  # fmt: skip

    def setup(self, start_time_s: float = 0.0, stop_time_s: float | None = None) -> int:
        self.start_s, self.stop_s = start_time_s, stop_time_s
        return 0

    def enter_init(self) -> int:
        stop = self.stop_s
        return self.lib.fmi3EnterInitializationMode(
            self.handle, False, 0.0, self.start_s, stop is not None, stop or 0.0
        )

    def do_step(self, t_s: float, h_s: float) -> int:
        flags = [c_bool() for _ in range(3)]
        last = c_double()
        refs = [ctypes.byref(f) for f in flags]
        return self.lib.fmi3DoStep(self.handle, t_s, h_s, True, *refs, ctypes.byref(last))

    def get(self, ty: str, vrs: list[int]) -> tuple[int, list]:
        n = len(vrs)
        vr_arr, val_arr = (c_uint32 * n)(*vrs), (C_TYPES[ty] * n)()
        status = getattr(self.lib, f"fmi3Get{FMI3_NAMES[ty]}")(self.handle, vr_arr, n, val_arr, n)
        return status, list(val_arr)

    def set(self, ty: str, vrs: list[int], values: list) -> int:
        n = len(vrs)
        if ty == "Boolean":  # C bool: any non-zero value is true on the way in
            values = [bool(v) for v in values]
        vr_arr, val_arr = (c_uint32 * n)(*vrs), (C_TYPES[ty] * n)(*values)
        return getattr(self.lib, f"fmi3Set{FMI3_NAMES[ty]}")(self.handle, vr_arr, n, val_arr, n)
