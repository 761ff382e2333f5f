"""Every robot's raw scans during a run (``fleetsim run --record-scans``).

:class:`ScanLog` keeps, per step and scanner, the ranges (float32, REP 117 special values)
and the stamp of the scan; :meth:`ScanLog.write` stores them in ``scans.npz`` (arrays
``stamp_<k>`` (N,) and ``ranges_<k>`` (N, beams) for scanner ``k``) and returns the manifest
entry: file, SHA-256 and one description per scanner in the form ``fleetsim record`` uses
(``robot``, ``frame_id``, mount ``x, y, yaw`` in ``<robot>/base_link``, ``angle_min``,
``angle_increment``, ``range_min``, ``range_max``, ``time_increment``, ``scan_time``).
:func:`read_scans` checks and loads them back.
"""
from __future__ import annotations

import hashlib
import zipfile
from pathlib import Path

import numpy as np

from fleetsim.core.errors import UsageError

SCAN_FILE = "scans.npz"


def scanner_meta(scanner) -> dict:
    """The description of one :class:`~fleetsim.sim.scanner.Scanner` that a bag exporter needs."""
    cfg = scanner.config
    return {"frame_id": scanner.frame_id, "x": scanner.mount.x, "y": scanner.mount.y, "yaw": scanner.mount.yaw,
            "angle_min": float(cfg.local_angles()[0]), "angle_increment": cfg.angle_increment,
            "range_min": cfg.range_min_m, "range_max": cfg.range_max_m,
            "time_increment": cfg.beam_time_s if scanner.distorted else 0.0, "scan_time": cfg.rotation_time_s}


class ScanLog:
    """Collects the scans of every robot of ``world``, one :meth:`add` per step."""

    def __init__(self, world):
        self.scanners = [{"robot": r.name, **scanner_meta(s)} for r in world.robots for s in r.scanners]
        self.stamps: list[list[float]] = [[] for _ in self.scanners]
        self.ranges: list[list[np.ndarray]] = [[] for _ in self.scanners]

    def add(self, world) -> None:
        scans = [s for r in world.robots for s in world.observations[r.name].scans]
        for k, scan in enumerate(scans):
            self.stamps[k].append(scan.stamp)
            self.ranges[k].append(np.asarray(scan.ranges, np.float32))

    def write(self, out_dir: str | Path) -> dict:
        path = Path(out_dir) / SCAN_FILE
        arrays = {}
        for k in range(len(self.scanners)):
            arrays[f"stamp_{k}"] = np.array(self.stamps[k], np.float64)
            arrays[f"ranges_{k}"] = np.array(self.ranges[k], np.float32)
        np.savez_compressed(path, **arrays)
        return {"file": path.name, "sha256": hashlib.sha256(path.read_bytes()).hexdigest(),
                "steps": len(self.stamps[0]) if self.scanners else 0, "scanners": self.scanners}


def read_scans(run_dir: str | Path, entry: dict) -> list[tuple[np.ndarray, np.ndarray]]:
    """``(stamps (N,), ranges (N, beams))`` per scanner of a run's ``scans`` manifest entry.

    Raises ValueError naming the file for a missing, corrupt or inconsistent scan file."""
    path = Path(run_dir) / entry["file"]
    if not path.exists():
        raise UsageError(f"{path}: scan file listed in the manifest is missing")
    if hashlib.sha256(path.read_bytes()).hexdigest() != entry["sha256"]:
        raise UsageError(f"{path}: SHA-256 differs from the manifest (corrupt or truncated)")
    try:
        with np.load(path) as z:
            out = [(z[f"stamp_{k}"], z[f"ranges_{k}"]) for k in range(len(entry["scanners"]))]
    except (OSError, KeyError, ValueError, zipfile.BadZipFile) as err:
        raise UsageError(f"{path}: cannot read scans ({err})") from None
    for k, (stamps, ranges) in enumerate(out):
        if len(stamps) != entry["steps"] or len(ranges) != entry["steps"]:
            raise UsageError(f"{path}: scanner {entry['scanners'][k]['frame_id']!r} has {len(stamps)} stamps and "
                             f"{len(ranges)} scans, the manifest says {entry['steps']} steps")
    return out
