"""Package attributes loaded on first use (PEP 562), so that importing a package stays light."""
from __future__ import annotations

import importlib
import sys


def lazy_exports(package: str, table: dict[str, str]):
    """``(__getattr__, __dir__)`` for ``package``: a name of ``table`` (public name -> the
    submodule defining it) is imported from that submodule on first access and kept in the
    package's namespace."""
    def __getattr__(name: str):
        if name in table:
            value = getattr(importlib.import_module(f".{table[name]}", package), name)
            setattr(sys.modules[package], name, value)
            return value
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    def __dir__() -> list[str]:
        return sorted(set(vars(sys.modules[package])) | set(table))
    return __getattr__, __dir__
