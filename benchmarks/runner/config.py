"""Study configuration: ``benchmarks/studies/<study>.yaml`` loaded into the study's frozen dataclass.

A file has a ``full`` section (the published configuration), an optional ``quick``
section (the CI smoke run) whose keys replace those of ``full``, and an optional
``targets`` section: summary key -> the figure the study sets out to reach, as text
(``steps_per_s: ">= 300"``), which its tables print beside the measured one. The dataclass has no
defaults: the YAML file is the single place a study's numbers live. Unknown or missing
keys and values of the wrong type are errors that name the file and the key.
"""
from __future__ import annotations

import dataclasses
import re
import typing
from pathlib import Path

import yaml

from fleetsim.core.errors import UsageError

CONFIG_DIR = Path(__file__).resolve().parents[1] / "studies"
SECTIONS = ("full", "quick", "targets")


def config_path(study: str) -> Path:
    return CONFIG_DIR / f"{study}.yaml"


def load_config(cls, study: str, quick: bool = False, path: str | Path | None = None):
    """The ``cls`` instance described by ``path`` (default ``benchmarks/studies/<study>.yaml``)."""
    path = Path(path) if path is not None else config_path(study)
    try:
        data = yaml.safe_load(path.read_text())
    except FileNotFoundError:
        raise UsageError(f"{study}: no configuration file {path}") from None
    if not isinstance(data, dict) or not isinstance(data.get("full"), dict):
        raise UsageError(f"{path}: needs a mapping with a 'full' section")
    bad = set(data) - set(SECTIONS)
    if bad:
        raise UsageError(f"{path}: unknown section(s) {sorted(bad)}; sections: {', '.join(SECTIONS)}")
    values = dict(data["full"])
    if quick:
        values.update(data.get("quick") or {})
    return from_mapping(cls, values, str(path))


def load_targets(study: str, path: str | Path | None = None) -> dict[str, str]:
    """The ``targets`` section of ``benchmarks/studies/<study>.yaml`` (empty where it has none)."""
    path = Path(path) if path is not None else config_path(study)
    data = yaml.safe_load(path.read_text()) or {}
    targets = data.get("targets") or {}
    if not isinstance(targets, dict) or not all(isinstance(k, str) and isinstance(v, str) for k, v in targets.items()):
        raise UsageError(f"{path}: targets must map summary keys to text such as '>= 300', got {targets!r}")
    return targets


_TARGET = re.compile(r"^(>=|<=|==|>|<)\s*([-+]?[0-9][0-9,]*(?:\.[0-9]+)?)\s*(%|x|m|µs)?$")


def meets(value: float, target: str) -> bool:
    """Whether ``value`` reaches ``target``, a comparison such as ``">= 300"``, ``"<= 0.07 m"``
    or ``">= 95%"`` (a percentage compares with a fraction: 0.95)."""
    m = _TARGET.match(target.strip())
    if not m:
        raise UsageError(f"target {target!r}: expected a comparison like '>= 300', '<= 0.07 m' or '>= 95%'")
    op, number, unit = m.groups()
    x = float(number.replace(",", "")) / (100 if unit == "%" else 1)
    return {">=": value >= x, "<=": value <= x, "==": value == x, ">": value > x, "<": value < x}[op]


def from_mapping(cls, values: dict, where: str):
    """Build the frozen dataclass ``cls`` from plain YAML values, checking every field."""
    hints = typing.get_type_hints(cls)
    fields = [f.name for f in dataclasses.fields(cls)]
    unknown = set(values) - set(fields)
    if unknown:
        raise UsageError(f"{where}: unknown key(s) {sorted(unknown)}; {cls.__name__} has: {', '.join(fields)}")
    missing = [f for f in fields if f not in values]
    if missing:
        raise UsageError(f"{where}: missing key(s) {missing} of {cls.__name__}")
    return cls(**{name: _coerce(values[name], hints[name], f"{where}: {name}") for name in fields})


def _coerce(value, hint, where: str):
    """``value`` as type ``hint`` (int, float, str, bool, tuple[X, ...]), or ValueError."""
    origin = typing.get_origin(hint)
    if origin is tuple:
        if not isinstance(value, (list, tuple)):
            raise UsageError(f"{where}: expected a list, got {value!r}")
        item = typing.get_args(hint)[0]
        return tuple(_coerce(v, item, f"{where}[{i}]") for i, v in enumerate(value))
    if hint is float and isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    if hint in (int, str, bool) and type(value) is hint:
        return value
    raise UsageError(f"{where}: expected {getattr(hint, '__name__', hint)}, got {value!r}")
