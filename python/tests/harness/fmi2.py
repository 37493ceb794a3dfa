"""A raw FMI 2.0 Co-Simulation binding over ctypes, with a logger that collects messages.

This deliberately bypasses every master: misuse tests need to call functions in the wrong state,
with NULL arrays or bad arguments, which masters never do. ctypes releases the GIL around each
foreign call, so instances driven from Python threads really run concurrently inside the FMU.
"""

from __future__ import annotations

import ctypes
import threading
import zipfile
from ctypes import (
    CFUNCTYPE,
    POINTER,
    c_char_p,
    c_double,
    c_int,
    c_size_t,
    c_uint,
    c_void_p,
)
from dataclasses import dataclass, field
from pathlib import Path
from xml.etree import ElementTree

fmi2Component = c_void_p
fmi2ComponentEnvironment = c_void_p
fmi2FMUstate = c_void_p
fmi2ValueReference = c_uint
fmi2Real = c_double
fmi2Integer = c_int
fmi2Boolean = c_int
fmi2Status = c_int

OK, WARNING, DISCARD, ERROR, FATAL, PENDING = range(6)
STATUS_NAMES = ["fmi2OK", "fmi2Warning", "fmi2Discard", "fmi2Error", "fmi2Fatal", "fmi2Pending"]
MODEL_EXCHANGE, CO_SIMULATION = 0, 1
# fmi2StatusKind
DO_STEP_STATUS, PENDING_STATUS, LAST_SUCCESSFUL_TIME, TERMINATED = range(4)

# The logger is variadic in C. The FMUs of this project always call it with the format "%s" and
# the text as the first variadic argument; on x86-64 SysV the first six integer/pointer arguments
# of a variadic call travel in the same registers as a fixed-argument call, so a six-argument
# callback reads them. The sixth is taken as a raw pointer and only dereferenced when the format
# asks for a string, so a message with no argument cannot make us read garbage.
LOGGER_TYPE = CFUNCTYPE(None, c_void_p, c_char_p, c_int, c_char_p, c_char_p, c_void_p)
STEP_FINISHED_TYPE = CFUNCTYPE(None, c_void_p, c_int)
ALLOCATE_TYPE = CFUNCTYPE(c_void_p, c_size_t, c_size_t)
FREE_TYPE = CFUNCTYPE(None, c_void_p)


class CallbackFunctions(ctypes.Structure):
    _fields_ = [
        ("logger", LOGGER_TYPE),
        ("allocateMemory", c_void_p),
        ("freeMemory", c_void_p),
        ("stepFinished", c_void_p),
        ("componentEnvironment", c_void_p),
    ]


_LIBC = ctypes.CDLL(None)


@dataclass
class LogRecord:
    env: int | None
    instance_name: str
    status: int
    category: str
    message: str


@dataclass
class RecordLog:
    """The records a C logger callback appends, thread-safe: the FMI 2.0 `Logger` and the
    FMI 3.0 one (`harness.fmi3`) differ only in their callback."""

    records: list = field(default_factory=list)
    _lock: threading.Lock = field(default_factory=threading.Lock)

    def append(self, record) -> None:
        with self._lock:
            self.records.append(record)

    def messages(self, min_status: int = OK) -> list[str]:
        with self._lock:
            return [r.message for r in self.records if r.status >= min_status]

    def clear(self) -> None:
        with self._lock:
            self.records.clear()


@dataclass
class Logger(RecordLog):
    """Collects every message the FMU logs (`LogRecord`s); thread-safe."""

    def __post_init__(self) -> None:
        def callback(env, name, status, category, fmt, arg):
            fmt_s = (fmt or b"").decode(errors="replace")
            if "%s" in fmt_s and arg:
                text = fmt_s.replace("%s", ctypes.string_at(arg).decode(errors="replace"), 1)
            else:
                text = fmt_s
            record = LogRecord(
                env=env,
                instance_name=(name or b"").decode(errors="replace"),
                status=status,
                category=(category or b"").decode(errors="replace"),
                message=text,
            )
            self.append(record)

        self.c_callback = LOGGER_TYPE(callback)


def _proto(lib: ctypes.CDLL, name: str, restype, *argtypes) -> None:
    f = getattr(lib, name)
    f.restype = restype
    f.argtypes = list(argtypes)


class Fmi2Library:
    """One loaded FMU binary with the prototypes of all 34 common + Co-Simulation functions."""

    FUNCTIONS = [
        "fmi2GetTypesPlatform",
        "fmi2GetVersion",
        "fmi2SetDebugLogging",
        "fmi2Instantiate",
        "fmi2FreeInstance",
        "fmi2SetupExperiment",
        "fmi2EnterInitializationMode",
        "fmi2ExitInitializationMode",
        "fmi2Terminate",
        "fmi2Reset",
        "fmi2GetReal",
        "fmi2GetInteger",
        "fmi2GetBoolean",
        "fmi2GetString",
        "fmi2SetReal",
        "fmi2SetInteger",
        "fmi2SetBoolean",
        "fmi2SetString",
        "fmi2GetFMUstate",
        "fmi2SetFMUstate",
        "fmi2FreeFMUstate",
        "fmi2SerializedFMUstateSize",
        "fmi2SerializeFMUstate",
        "fmi2DeSerializeFMUstate",
        "fmi2GetDirectionalDerivative",
        "fmi2SetRealInputDerivatives",
        "fmi2GetRealOutputDerivatives",
        "fmi2DoStep",
        "fmi2CancelStep",
        "fmi2GetStatus",
        "fmi2GetRealStatus",
        "fmi2GetIntegerStatus",
        "fmi2GetBooleanStatus",
        "fmi2GetStringStatus",
    ]

    def __init__(self, so_path: Path):
        self.path = Path(so_path)
        lib = ctypes.CDLL(str(self.path))
        self.lib = lib
        vr_p = POINTER(fmi2ValueReference)
        _proto(lib, "fmi2GetTypesPlatform", c_char_p)
        _proto(lib, "fmi2GetVersion", c_char_p)
        _proto(
            lib,
            "fmi2SetDebugLogging",
            fmi2Status,
            fmi2Component,
            fmi2Boolean,
            c_size_t,
            POINTER(c_char_p),
        )
        _proto(
            lib,
            "fmi2Instantiate",
            fmi2Component,
            c_char_p,
            c_int,
            c_char_p,
            c_char_p,
            POINTER(CallbackFunctions),
            fmi2Boolean,
            fmi2Boolean,
        )
        _proto(lib, "fmi2FreeInstance", None, fmi2Component)
        _proto(
            lib,
            "fmi2SetupExperiment",
            fmi2Status,
            fmi2Component,
            fmi2Boolean,
            fmi2Real,
            fmi2Real,
            fmi2Boolean,
            fmi2Real,
        )
        for name in [
            "fmi2EnterInitializationMode",
            "fmi2ExitInitializationMode",
            "fmi2Terminate",
            "fmi2Reset",
            "fmi2CancelStep",
        ]:
            _proto(lib, name, fmi2Status, fmi2Component)
        # Arrays are declared as void pointers so tests can pass NULL.
        for ty in ["Real", "Integer", "Boolean", "String"]:
            _proto(lib, f"fmi2Get{ty}", fmi2Status, fmi2Component, vr_p, c_size_t, c_void_p)
            _proto(lib, f"fmi2Set{ty}", fmi2Status, fmi2Component, vr_p, c_size_t, c_void_p)
        _proto(lib, "fmi2GetFMUstate", fmi2Status, fmi2Component, POINTER(fmi2FMUstate))
        _proto(lib, "fmi2SetFMUstate", fmi2Status, fmi2Component, fmi2FMUstate)
        _proto(lib, "fmi2FreeFMUstate", fmi2Status, fmi2Component, POINTER(fmi2FMUstate))
        _proto(
            lib,
            "fmi2SerializedFMUstateSize",
            fmi2Status,
            fmi2Component,
            fmi2FMUstate,
            POINTER(c_size_t),
        )
        _proto(
            lib,
            "fmi2SerializeFMUstate",
            fmi2Status,
            fmi2Component,
            fmi2FMUstate,
            c_void_p,
            c_size_t,
        )
        _proto(
            lib,
            "fmi2DeSerializeFMUstate",
            fmi2Status,
            fmi2Component,
            c_void_p,
            c_size_t,
            POINTER(fmi2FMUstate),
        )
        _proto(lib, "fmi2DoStep", fmi2Status, fmi2Component, fmi2Real, fmi2Real, fmi2Boolean)
        _proto(lib, "fmi2GetRealStatus", fmi2Status, fmi2Component, c_int, POINTER(fmi2Real))
        _proto(lib, "fmi2GetBooleanStatus", fmi2Status, fmi2Component, c_int, POINTER(fmi2Boolean))

    def version(self) -> str:
        return self.lib.fmi2GetVersion().decode()

    def types_platform(self) -> str:
        return self.lib.fmi2GetTypesPlatform().decode()


@dataclass(frozen=True)
class ScalarVariable:
    name: str
    vr: int
    type: str
    causality: str
    variability: str
    start: str | None
    min: str | None = None
    max: str | None = None


@dataclass
class UnpackedFmu:
    """An FMU unzipped to a folder, with what the tests need from its model description."""

    root: Path
    model_identifier: str
    guid: str
    variables: dict[str, ScalarVariable]
    default_step_s: float | None
    log_categories: list[str] = field(default_factory=list)

    @property
    def so_path(self) -> Path:
        return self.root / "binaries" / "linux64" / f"{self.model_identifier}.so"

    @property
    def resource_uri(self) -> str:
        return (self.root / "resources").as_uri()

    def var(self, name: str) -> ScalarVariable:
        return self.variables[name]


def unpack_fmu(fmu: Path, into: Path) -> UnpackedFmu:
    """Unzip `fmu` into `into` and read GUID, model identifier and variables from its XML."""
    into.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(fmu) as z:
        z.extractall(into)
    return read_unpacked(into)


def read_unpacked(root: Path) -> UnpackedFmu:
    tree = ElementTree.parse(root / "modelDescription.xml")
    md = tree.getroot()
    cs = md.find("CoSimulation")
    assert cs is not None, "modelDescription.xml has no CoSimulation element"
    variables: dict[str, ScalarVariable] = {}
    for sv in md.iter("ScalarVariable"):
        type_el = next(iter(sv))
        variables[sv.get("name")] = ScalarVariable(
            name=sv.get("name"),
            vr=int(sv.get("valueReference")),
            type=type_el.tag,
            causality=sv.get("causality", "local"),
            variability=sv.get("variability", "continuous"),
            start=type_el.get("start"),
            min=type_el.get("min"),
            max=type_el.get("max"),
        )
    de = md.find("DefaultExperiment")
    step = float(de.get("stepSize")) if de is not None and de.get("stepSize") else None
    categories = [c.get("name") for c in md.iter("Category")]
    return UnpackedFmu(
        root=root,
        model_identifier=cs.get("modelIdentifier"),
        guid=md.get("guid"),
        variables=variables,
        default_step_s=step,
        log_categories=categories,
    )


class CallsAlike:
    """The calls of an instance that FMI 2.0 and FMI 3.0 make alike but for the functions' names
    (`harness.fmi3` has the FMI 3.0 `Instance`): a subclass sets `PREFIX` ("fmi2", "fmi3"),
    `FMU_STATE` (how its names spell "FMU state") and `DESERIALIZE`, and `c` (the loaded
    library) and `handle` (the instance) on each object."""

    PREFIX: str
    FMU_STATE: str
    DESERIALIZE: str
    c: ctypes.CDLL
    handle: int | None

    def _fn(self, name: str):
        """The C function `PREFIX + name`, `FMU_STATE` substituted for "{state}"."""
        return getattr(self.c, self.PREFIX + name.format(state=self.FMU_STATE))

    def __bool__(self) -> bool:
        return bool(self.handle)

    def free(self) -> None:
        if self.handle:
            self._fn("FreeInstance")(self.handle)
            self.handle = None

    def exit_init(self) -> int:
        return self._fn("ExitInitializationMode")(self.handle)

    def set_debug_logging(self, on: bool, categories: list[str]) -> int:
        arr = (c_char_p * len(categories))(*[c.encode() for c in categories])
        return self._fn("SetDebugLogging")(self.handle, bool(on), len(categories), arr)

    def terminate(self) -> int:
        return self._fn("Terminate")(self.handle)

    def reset(self) -> int:
        return self._fn("Reset")(self.handle)

    # FMU state
    def get_state(self) -> tuple[int, c_void_p]:
        state = c_void_p()
        return self._fn("Get{state}")(self.handle, ctypes.byref(state)), state

    def set_state(self, state: c_void_p) -> int:
        return self._fn("Set{state}")(self.handle, state)

    def free_state(self, state: c_void_p) -> int:
        return self._fn("Free{state}")(self.handle, ctypes.byref(state))

    def serialize(self, state: c_void_p) -> tuple[int, bytes]:
        size = c_size_t()
        status = self._fn("Serialized{state}Size")(self.handle, state, ctypes.byref(size))
        if status != OK:
            return status, b""
        buf = ctypes.create_string_buffer(size.value)
        status = self._fn("Serialize{state}")(self.handle, state, buf, size.value)
        return status, buf.raw

    def deserialize(self, data: bytes) -> tuple[int, c_void_p]:
        state = c_void_p()
        buf = ctypes.create_string_buffer(data, len(data))
        deserialize = self._fn(self.DESERIALIZE + "{state}")
        return deserialize(self.handle, buf, len(data), ctypes.byref(state)), state


class Instance(CallsAlike):
    """One fmi2Component, with typed get/set helpers that return (status, values)."""

    PREFIX, FMU_STATE, DESERIALIZE = "fmi2", "FMUstate", "DeSerialize"

    def __init__(
        self,
        lib: Fmi2Library,
        guid: str,
        resource_uri: str | None,
        name: str = "instance",
        logging_on: bool = True,
        logger: Logger | None = None,
        env: int = 0x5EED,
    ):
        self.lib = lib
        self.c = lib.lib
        self.logger = logger or Logger()
        self.env = env
        self.name = name
        self._callbacks = CallbackFunctions(
            logger=self.logger.c_callback,
            allocateMemory=ctypes.cast(_LIBC.calloc, c_void_p).value,
            freeMemory=ctypes.cast(_LIBC.free, c_void_p).value,
            stepFinished=None,
            componentEnvironment=env,
        )
        self.handle = lib.lib.fmi2Instantiate(
            name.encode(),
            CO_SIMULATION,
            guid.encode() if guid is not None else None,
            resource_uri.encode() if resource_uri is not None else None,
            ctypes.byref(self._callbacks),
            0,
            1 if logging_on else 0,
        )

    # Lifecycle
    def setup(self, start_time_s: float = 0.0, stop_time_s: float | None = None) -> int:
        return self.lib.lib.fmi2SetupExperiment(
            self.handle, 0, 0.0, start_time_s, stop_time_s is not None, stop_time_s or 0.0
        )

    def enter_init(self) -> int:
        return self.lib.lib.fmi2EnterInitializationMode(self.handle)

    def initialize(self, start_time_s: float = 0.0, before_exit=None) -> None:
        """SetupExperiment, EnterInitializationMode, (callback), ExitInitializationMode; all OK."""
        for step, status in [
            ("fmi2SetupExperiment", self.setup(start_time_s)),
            ("fmi2EnterInitializationMode", self.enter_init()),
        ]:
            assert status == OK, f"{step} returned {STATUS_NAMES[status]}: {self.logger.messages()}"
        if before_exit is not None:
            before_exit(self)
        status = self.exit_init()
        assert status == OK, f"fmi2ExitInitializationMode returned {STATUS_NAMES[status]}"

    def do_step(self, t_s: float, h_s: float) -> int:
        return self.lib.lib.fmi2DoStep(self.handle, t_s, h_s, 1)

    # Variables
    _C_TYPES = {"Real": c_double, "Integer": c_int, "Boolean": c_int}

    def get(self, ty: str, vrs: list[int]) -> tuple[int, list]:
        n = len(vrs)
        vr_arr = (fmi2ValueReference * n)(*vrs)
        val_arr = (self._C_TYPES[ty] * n)()
        status = getattr(self.lib.lib, f"fmi2Get{ty}")(self.handle, vr_arr, n, val_arr)
        return status, list(val_arr)

    def set(self, ty: str, vrs: list[int], values: list) -> int:
        n = len(vrs)
        vr_arr = (fmi2ValueReference * n)(*vrs)
        val_arr = (self._C_TYPES[ty] * n)(*values)
        return getattr(self.lib.lib, f"fmi2Set{ty}")(self.handle, vr_arr, n, val_arr)

    def get_real(self, vrs: list[int]) -> tuple[int, list[float]]:
        return self.get("Real", vrs)

    def set_real(self, vrs: list[int], values: list[float]) -> int:
        return self.set("Real", vrs, values)
