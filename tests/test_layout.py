"""The package layout: one import namespace (``fleetsim.*``), the import rules of docs/design.md
checked on every module's import statements, and pyproject.toml listing every package."""
import ast
import os
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
# top-level folder -> the package it installs as
FOLDERS = {"fleetsim": "fleetsim", "detector": "fleetsim.detector", "localization": "fleetsim.localization",
           "worlds": "fleetsim.worlds", "benchmarks": "fleetsim.benchmarks"}


def test_import_fleetsim_beside_a_users_own_worlds_and_detector_folders(tmp_path):
    for name in ("worlds", "detector", "localization", "benchmarks"):
        (tmp_path / name).mkdir()
        (tmp_path / name / "__init__.py").write_text("")
    code = ("import fleetsim, fleetsim.detector, fleetsim.detector.grids.representations, fleetsim.worlds, fleetsim.benchmarks\n"
            "from fleetsim import World, worlds\n"
            "w = World('lab', ('cob',), seed=0); w.step()\n"
            "assert worlds.load('lab').name\n"
            "print(fleetsim.detector.__file__)")
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    p = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True, text=True,
                       timeout=120)
    assert p.returncode == 0, p.stderr
    assert Path(p.stdout.strip()).resolve() == ROOT / "detector" / "__init__.py"


def _module_name(path: Path) -> str:
    rel = path.relative_to(ROOT).with_suffix("")
    parts = [FOLDERS[rel.parts[0]], *rel.parts[1:]]
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imported(path: Path) -> set[str]:
    return _imports_of(path.read_text(), _module_name(path), path.name == "__init__.py")


def _imports_of(source: str, module: str, is_package: bool) -> set[str]:
    """The project modules ``source`` imports (absolute names; ``from a import b`` counts as ``a.b``)."""
    package = module if is_package else module.rpartition(".")[0]
    out = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(anchor + ([base] if base else []))
            out.update(f"{base}.{a.name}" for a in node.names)
    return {m for m in out if m.split(".")[0] in FOLDERS}


def _breaks(imported: set[str], allowed: tuple[str, ...]) -> set[str]:
    return {m for m in imported if not any(m == a or m.startswith(a + ".") for a in allowed)}


def _modules(folder: str) -> list[Path]:
    return sorted((ROOT / folder).rglob("*.py"))


CORE = "fleetsim.core"
RULES = {  # folder -> the packages its modules may import from; every layer may import the bottom one
    "fleetsim/core": (CORE,),
    "worlds": ("fleetsim.worlds", CORE),
    "localization": ("fleetsim.localization", "fleetsim.worlds", CORE),
    "detector": ("fleetsim.detector", "fleetsim.localization", "fleetsim.worlds", CORE),
}


@pytest.mark.parametrize("folder", RULES)
def test_import_rules(folder):
    bad = {f"{p.relative_to(ROOT)}: {m}" for p in _modules(folder) for m in _breaks(_imported(p), RULES[folder])}
    assert not bad, sorted(bad)


def test_the_bottom_layer_imports_only_the_standard_library_and_numpy():
    """Beyond ``import fleetsim`` itself, every module of ``fleetsim.core`` loads only numpy."""
    code = ("import sys, fleetsim; before = set(sys.modules)\n"
            "import pkgutil, importlib, fleetsim.core as c\n"
            "[importlib.import_module('fleetsim.core.' + m.name) for m in pkgutil.iter_modules(c.__path__)]\n"
            "new = {m.split('.')[0] for m in set(sys.modules) - before}\n"
            "bad = new - {'fleetsim', 'numpy'} - set(sys.stdlib_module_names)\n"
            "assert not bad, bad")
    subprocess.run([sys.executable, "-c", code], check=True, cwd=ROOT)


def test_the_import_rule_check_sees_a_break():
    source = ("from fleetsim.localization.scan import Scan\nfrom . import grid\n"
              "def f():\n    from fleetsim import world, worlds\n    from ..envs import fleet_v0\n")
    imported = _imports_of(source, "fleetsim.detector.probe", False)
    assert imported == {"fleetsim.localization.scan.Scan", "fleetsim.detector.grid", "fleetsim.world",
                        "fleetsim.worlds", "fleetsim.envs.fleet_v0"}
    assert _breaks(imported, RULES["detector"]) == {"fleetsim.world", "fleetsim.envs.fleet_v0"}


def test_no_module_imports_the_old_top_level_names():
    tests = {p: _imports_of(p.read_text(), f"tests.{p.stem}", False) for p in _modules("tests")}
    code = {p: _imported(p) for folder in FOLDERS for p in _modules(folder)}
    bad = {f"{p.relative_to(ROOT)}: {m}" for p, names in {**tests, **code}.items() for m in names
           if m.split(".")[0] != "fleetsim"}
    assert not bad, sorted(bad)


def test_pyproject_lists_every_package_and_maps_the_top_level_folders():
    tool = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    assert tool["package-dir"] == {package: folder for folder, package in FOLDERS.items()}
    packages = {_module_name(p) for folder in FOLDERS for p in (ROOT / folder).rglob("__init__.py")}
    assert sorted(tool["packages"]) == sorted(packages)
    assert set(tool["package-data"]) <= packages


def test_the_package_imports_nothing_of_the_detector_or_torch():
    """``import fleetsim.detector.grids.representations`` loads, beyond ``import fleetsim`` itself, only modules
    of ``fleetsim.detector``, ``fleetsim.localization``, ``fleetsim.worlds`` and the bottom layer
    ``fleetsim.core``; no torch."""
    code = ("import sys, fleetsim; before = set(sys.modules); import fleetsim.detector.grids.representations\n"
            "new = {m for m in set(sys.modules) - before if m.startswith('fleetsim')}\n"
            "bad = {m for m in new if not m.startswith(('fleetsim.detector', 'fleetsim.localization', "
            "'fleetsim.worlds', 'fleetsim.core'))} | ({'torch'} & set(sys.modules))\n"
            "assert not bad, bad\nassert 'fleetsim.detector.grids.representations' in new")
    subprocess.run([sys.executable, "-c", code], check=True, cwd=ROOT)


MAX_LINES = 500


def test_no_python_file_is_over_500_lines():
    files = [p for folder in (*FOLDERS, "tests") for p in _modules(folder)]
    long = {str(p.relative_to(ROOT)): n for p in files if (n := len(p.read_text().splitlines())) > MAX_LINES}
    assert not long, long
