"""How commands and paths are written into files that travel (weights' metadata, results):
relative to the working directory where they lie inside it, else by their last two parts, so a
shipped file never names the layout of the machine that made it; and whether fleetsim runs
from its repository (:func:`checkout_root`), where a git commit and the committed results
mean something."""
from __future__ import annotations

import os
import shlex
import sys
from pathlib import Path

ELIDED = "..."     # stands for the part of a path outside the working directory


def portable_path(path: str | os.PathLike | None, cwd: str | os.PathLike | None = None) -> str | None:
    """``path`` as a shipped file records it: relative to ``cwd`` (default: the working
    directory) when inside it; else ``…/PARENT/NAME``. A relative path stays as given."""
    if path is None:
        return None
    p = Path(path)
    if not p.is_absolute():
        return str(path)
    base = Path(cwd or os.getcwd()).resolve()
    try:
        return p.resolve().relative_to(base).as_posix()
    except ValueError:
        return "/".join((ELIDED, *p.parts[-2:]))


def command_line(argv: list[str] | None = None, program: str = "fleetsim") -> str:
    """The command that ran (``sys.argv[1:]`` by default), its path arguments made portable
    (:func:`portable_path`), ``--flag=PATH`` forms included."""
    def token(t: str) -> str:
        flag, eq, value = t.partition("=")
        if eq and flag.startswith("-") and os.path.isabs(value):
            return f"{flag}={portable_path(value)}"
        return portable_path(t) if os.path.isabs(t) else t
    return " ".join([program, *(shlex.quote(token(t)) for t in (sys.argv[1:] if argv is None else argv))])


def checkout_root(root: str | os.PathLike | None = None) -> Path | None:
    """The repository folder when fleetsim runs from a checkout (``pyproject.toml`` beside the
    ``fleetsim/`` and ``benchmarks/studies/`` folders), None for an installed package;
    ``root`` is the folder to test (default: the one this package's checkout would be)."""
    base = Path(root) if root is not None else Path(__file__).resolve().parents[2]
    parts = (base / "pyproject.toml", base / "fleetsim" / "core", base / "benchmarks" / "studies")
    return base if parts[0].is_file() and parts[1].is_dir() and parts[2].is_dir() else None
