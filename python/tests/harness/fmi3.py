"""An FMI 3.0 Co-Simulation instance through ctypes, with the method names of `harness.fmi2`'s
`Instance` (so that a test can play the same calls through either version): the FMI 3.0 binary
of a `dist/fmi3/` archive, its `logMessage` records, typed get / set by the FMI 2.0 type names
(Real is fmi3Float64, Integer fmi3Int32), the FMU state."""

from __future__ import annotations

import ctypes
import threading
from ctypes import (
    CFUNCTYPE,
    POINTER,
    c_bool,
    c_char_p,
    c_double,
    c_int,
    c_int32,
    c_size_t,
    c_uint8,
    c_uint32,
    c_void_p,
)
from dataclasses import dataclass, field
from pathlib import Path

LOG_TYPE = CFUNCTYPE(None, c_void_p, c_int, c_char_p, c_char_p)
C_TYPES = {"Real": c_double, "Integer": c_int32, "Boolean": c_bool}
FMI3_NAMES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}


@dataclass
class LogRecord:
    status: int
    category: str
    message: str


@dataclass
class Logger:
    """Collects every message the FMU logs; thread-safe."""

    records: list[LogRecord] = field(default_factory=list)
    _lock: threading.Lock = field(default_factory=threading.Lock)

    def __post_init__(self) -> None:
        def callback(env, status, category, message):
            record = LogRecord(
                status, (category or b"").decode(errors="replace"),
                (message or b"").decode(errors="replace"),
            )  # fmt: skip
            with self._lock:
                self.records.append(record)

        self.c_callback = LOG_TYPE(callback)

    def clear(self) -> None:
        with self._lock:
            self.records.clear()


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
    _proto(lib, "fmi3SerializeFMUState", vp, vp, POINTER(c_uint8), c_size_t)
    _proto(lib, "fmi3DeserializeFMUState", vp, POINTER(c_uint8), c_size_t, POINTER(vp))
    return lib


class Instance:
    """One fmi3Instance. `setup` keeps the start and stop times for the next
    `enter_init` (FMI 3.0 passes them to fmi3EnterInitializationMode) and returns fmi3OK."""

    def __init__(self, lib: ctypes.CDLL, token: str, resource_path: str | None, name: str):
        self.lib = lib
        self.logger = Logger()
        self.start_s, self.stop_s = 0.0, None
        self.handle = lib.fmi3InstantiateCoSimulation(
            name.encode(), token.encode(),
            resource_path.encode() if resource_path is not None else None,
            False, True, False, False, None, 0, None, self.logger.c_callback, None,
        )  # fmt: skip

    def __bool__(self) -> bool:
        return bool(self.handle)

    def free(self) -> None:
        if self.handle:
            self.lib.fmi3FreeInstance(self.handle)
            self.handle = None

    def setup(self, start_time_s: float = 0.0, stop_time_s: float | None = None) -> int:
        self.start_s, self.stop_s = start_time_s, stop_time_s
        return 0

    def enter_init(self) -> int:
        stop = self.stop_s
        return self.lib.fmi3EnterInitializationMode(
            self.handle, False, 0.0, self.start_s, stop is not None, stop or 0.0
        )

    def exit_init(self) -> int:
        return self.lib.fmi3ExitInitializationMode(self.handle)

    def set_debug_logging(self, on: bool, categories: list[str]) -> int:
        arr = (c_char_p * len(categories))(*[c.encode() for c in categories])
        return self.lib.fmi3SetDebugLogging(self.handle, bool(on), len(categories), arr)

    def do_step(self, t_s: float, h_s: float) -> int:
        flags = [c_bool() for _ in range(3)]
        last = c_double()
        refs = [ctypes.byref(f) for f in flags]
        return self.lib.fmi3DoStep(self.handle, t_s, h_s, True, *refs, ctypes.byref(last))

    def terminate(self) -> int:
        return self.lib.fmi3Terminate(self.handle)

    def reset(self) -> int:
        return self.lib.fmi3Reset(self.handle)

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

    def get_state(self) -> tuple[int, c_void_p]:
        state = c_void_p()
        return self.lib.fmi3GetFMUState(self.handle, ctypes.byref(state)), state

    def set_state(self, state: c_void_p) -> int:
        return self.lib.fmi3SetFMUState(self.handle, state)

    def free_state(self, state: c_void_p) -> int:
        return self.lib.fmi3FreeFMUState(self.handle, ctypes.byref(state))

    def serialize(self, state: c_void_p) -> tuple[int, bytes]:
        size = c_size_t()
        status = self.lib.fmi3SerializedFMUStateSize(self.handle, state, ctypes.byref(size))
        if status != 0:
            return status, b""
        buf = (c_uint8 * size.value)()
        status = self.lib.fmi3SerializeFMUState(self.handle, state, buf, size.value)
        return status, bytes(buf)

    def deserialize(self, data: bytes) -> tuple[int, c_void_p]:
        state = c_void_p()
        buf = (c_uint8 * len(data)).from_buffer_copy(data)
        status = self.lib.fmi3DeserializeFMUState(self.handle, buf, len(data), ctypes.byref(state))
        return status, state
