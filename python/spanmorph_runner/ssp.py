"""Read an SSP 1.0 archive: components, connections and named parameter sets (.ssv)."""

from __future__ import annotations

import zipfile
from dataclasses import dataclass, field
from pathlib import Path, PurePosixPath
from xml.etree import ElementTree


class SspError(Exception):
    """The archive is not a system this runner can fly."""


def _local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1]


def _kids(el: ElementTree.Element, name: str) -> list[ElementTree.Element]:
    return [c for c in el if _local(c.tag) == name]


def _all(el: ElementTree.Element, name: str) -> list[ElementTree.Element]:
    return [c for c in el.iter() if _local(c.tag) == name]


def _value(param: ElementTree.Element):
    for typed in param:
        kind, raw = _local(typed.tag), typed.get("value")
        if kind == "Real":
            return float(raw)
        if kind == "Integer":
            return int(raw)
        if kind == "Boolean":
            return raw.strip().lower() in ("true", "1")
        if kind == "String":
            return raw
    raise SspError(f"parameter {param.get('name')!r} has no typed value")


@dataclass(frozen=True)
class Connection:
    start_component: str
    start_variable: str
    end_component: str
    end_variable: str


@dataclass
class SspSystem:
    path: Path
    name: str
    components: dict[str, str]  # component name -> FMU path inside the archive
    connections: list[Connection]
    # set name -> component -> variable -> value, in the archive's order
    parameter_sets: dict[str, dict[str, dict]] = field(default_factory=dict)
    set_descriptions: dict[str, str] = field(default_factory=dict)
    stop_time_s: float | None = None

    def extract_fmus(self, into: Path) -> dict[str, Path]:
        """Copy each component's FMU out of the archive (one file per distinct FMU)."""
        into.mkdir(parents=True, exist_ok=True)
        out = {}
        try:
            with zipfile.ZipFile(self.path) as z:
                for comp, source in self.components.items():
                    target = into / PurePosixPath(source).name
                    if not target.exists() or target.stat().st_size != z.getinfo(source).file_size:
                        target.write_bytes(z.read(source))
                    _check_fmu(target, f"{self.path}: {comp}'s {source}")
                    out[comp] = target
        except (KeyError, zipfile.BadZipFile) as e:
            raise SspError(f"{self.path}: not a readable SSP ({e})") from e
        return out


def _check_fmu(path: Path, what: str) -> None:
    """An FMU is a zip archive with a modelDescription.xml (a truncated copy is neither)."""
    try:
        with zipfile.ZipFile(path) as z:
            z.getinfo("modelDescription.xml")
            bad = z.testzip()
    except (zipfile.BadZipFile, KeyError) as e:
        raise SspError(f"{what} is not a readable FMU ({e})") from e
    if bad is not None:
        raise SspError(f"{what} is not a readable FMU (bad CRC in {bad})")


def read_ssp(path: Path) -> SspSystem:
    path = Path(path)
    try:
        with zipfile.ZipFile(path) as z:
            ssd = ElementTree.fromstring(z.read("SystemStructure.ssd"))
            files = {n: z.read(n) for n in z.namelist() if n.endswith(".ssv")}
    except (OSError, KeyError, zipfile.BadZipFile, ElementTree.ParseError) as e:
        raise SspError(f"{path}: not a readable SSP ({e})") from e
    systems = _kids(ssd, "System")
    if len(systems) != 1:
        raise SspError(f"{path}: expected one ssd:System")
    system = systems[0]
    components: dict[str, str] = {}
    sets: dict[str, dict[str, dict]] = {}
    descriptions: dict[str, str] = {}
    for elements in _kids(system, "Elements"):
        for comp in _kids(elements, "Component"):
            name = comp.get("name")
            components[name] = comp.get("source")
            for binding in _all(comp, "ParameterBinding"):
                source = binding.get("source")
                if source is None:
                    roots = _kids(binding, "ParameterValues")
                else:
                    key = str(PurePosixPath(source))
                    if key not in files:
                        raise SspError(f"{path}: binding source {source!r} missing")
                    roots = [ElementTree.fromstring(files[key])]
                prefix = binding.get("prefix", "")
                for root in roots:
                    for pset in _all(root, "ParameterSet"):  # iter() includes the root
                        set_name = pset.get("name") or ""
                        descriptions.setdefault(set_name, pset.get("description") or "")
                        values = sets.setdefault(set_name, {}).setdefault(name, {})
                        for p in _all(pset, "Parameter"):
                            values[prefix + p.get("name")] = _value(p)
    connections = [
        Connection(
            c.get("startElement"),
            c.get("startConnector"),
            c.get("endElement"),
            c.get("endConnector"),
        )
        for block in _kids(system, "Connections")
        for c in _kids(block, "Connection")
    ]
    stop = None
    for exp in _all(ssd, "DefaultExperiment"):
        if exp.get("stopTime") is not None:
            stop = float(exp.get("stopTime"))
    return SspSystem(
        path, system.get("name") or path.stem, components, connections, sets, descriptions, stop
    )
