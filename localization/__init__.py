"""Localization layer: scan fusion, landmarks, the per-robot EKF, dead reckoning and cooperative fusion.

Imports neither the simulator nor ``fleetsim.detector``; the message types it reads live in
the bottom layer, ``fleetsim.core``.
The names below load on first use (PEP 562), so a light submodule such as
``fleetsim.localization.motion`` does not pull in the numba kernels of the others.
"""
from __future__ import annotations

from fleetsim.localization.lazy import lazy_exports

# public name -> the submodule that defines it
_LAZY = {"CORNER": "scan_landmarks", "POLE": "scan_landmarks", "FeatureConfig": "scan_landmarks", "Features": "scan_landmarks",
         "extract_features": "scan_landmarks",
         "fuse_scans": "fusion"}

__getattr__, __dir__ = lazy_exports(__name__, _LAZY)


__all__ = ["CORNER", "POLE", "FeatureConfig", "Features", "extract_features", "fuse_scans"]
