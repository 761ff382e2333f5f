"""The wheel carries every data file the code reads at run time: the shipped worlds, the
studies' configurations and worlds, the detector weights and their JSON companions. The
wheel is built offline from a copy of the checkout (a few seconds), once for the module."""
import os
import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
FOLDERS = {"fleetsim": "fleetsim", "detector": "fleetsim/detector", "localization": "fleetsim/localization",
           "worlds": "fleetsim/worlds", "benchmarks": "fleetsim/benchmarks"}
# Read only in a checkout (result files and the timing script of docs/results.md), never installed.
CHECKOUT_ONLY = ("benchmarks/results/", "benchmarks/runner/time_make_run.sh")


def _checkout_files() -> list[str]:
    """The checkout's files as git sees them (tracked, or new and not ignored)."""
    try:
        out = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                             capture_output=True, check=True, timeout=60).stdout
    except (OSError, subprocess.CalledProcessError):
        pytest.skip("needs a git checkout to copy")
    return [f for f in out.decode().split("\0") if f and (ROOT / f).is_file()]


@pytest.fixture(scope="module")
def wheel(tmp_path_factory) -> Path:
    """A wheel built by pip from a copy of the checkout, without network or build isolation."""
    tmp = tmp_path_factory.mktemp("wheel")
    src = tmp / "src"
    for f in _checkout_files():
        (src / f).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / f, src / f)
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "--no-index",
                    "-q", "-w", str(tmp / "dist"), str(src)], check=True, capture_output=True, timeout=300)
    (path,) = (tmp / "dist").glob("fleetsim-*.whl")
    return path


def _installed_path(rel: str) -> str:
    """Where checkout file ``rel`` lies in the wheel."""
    top, _, rest = rel.partition("/")
    return f"{FOLDERS[top]}/{rest}"


def test_the_data_files_the_code_names_are_in_the_wheel(wheel):
    from fleetsim.benchmarks.runner.config import CONFIG_DIR
    from fleetsim.benchmarks.studies.evalrows import STUDY_WORLDS
    from fleetsim.detector.weights import SHIPPED_DIR
    from fleetsim.worlds import DATA_DIR
    read = {DATA_DIR: "*.yaml", CONFIG_DIR: "*.yaml", STUDY_WORLDS: "*.yaml", SHIPPED_DIR: "*.[jp][st]*"}
    names = set(zipfile.ZipFile(wheel).namelist())
    for folder, pattern in read.items():
        files = [p.relative_to(ROOT).as_posix() for p in sorted(folder.glob(pattern))]
        assert files, f"{folder}: no {pattern} files"
        missing = [f for f in files if _installed_path(f) not in names]
        assert not missing, f"not in the wheel: {missing}"
    assert "fleetsim/benchmarks/studies/worlds/gen_storage_7.yaml" in names


def test_every_data_file_of_the_packages_is_in_the_wheel(wheel):
    """Beyond the folders above: a data file added anywhere in a package is installed too."""
    names = set(zipfile.ZipFile(wheel).namelist())
    data = [f for f in _checkout_files() if f.split("/")[0] in FOLDERS and not f.endswith(".py")
            and not f.startswith(CHECKOUT_ONLY)]
    assert data
    assert not [f for f in data if _installed_path(f) not in names]


def test_an_installed_wheel_finds_the_study_worlds(wheel, tmp_path):
    """Installed (not editable), a study reads its generated world from the package, not a
    shipped world of the same name."""
    target = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "--no-index", "-q", "--target",
                    str(target), str(wheel)], check=True, capture_output=True, timeout=300)
    code = ("import fleetsim; from fleetsim.benchmarks.studies.evalrows import world_source\n"
            "p = world_source('gen_storage_7'); print(fleetsim.__file__); print(p)")
    p = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, timeout=300,
                       env={**os.environ, "PYTHONPATH": str(target)})
    assert p.returncode == 0, p.stderr
    package, world = p.stdout.split()
    assert Path(package).is_relative_to(target) and Path(world).is_relative_to(target)
    assert Path(world).is_file()
