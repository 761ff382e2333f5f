"""Localization layer: scan messages, per-robot EKF and (later) cooperative fusion.

Imports neither the simulator nor ``fleetsim.detector``; owns the message types that cross layers.
The names below load on first use (PEP 562), so a light submodule such as
``fleetsim.localization.motion`` does not pull in the numba kernels of the others.
"""
from __future__ import annotations

from fleetsim.localization.lazy import lazy_exports

# public name -> the submodule that defines it
_LAZY = {"CORNER": "scan_landmarks", "POLE": "scan_landmarks", "FeatureConfig": "scan_landmarks", "Features": "scan_landmarks",
         "extract_features": "scan_landmarks", "RelativeDetection": "messages", "FUSED_BINS": "scan",
         "HitKind": "scan", "Mount": "scan", "Scan": "scan", "ScanTruth": "scan", "fuse_scans": "scan"}

__getattr__, __dir__ = lazy_exports(__name__, _LAZY)


__all__ = ["CORNER", "FUSED_BINS", "POLE", "FeatureConfig", "Features", "HitKind", "Mount", "RelativeDetection", "Scan",
           "ScanTruth", "extract_features", "fuse_scans"]
