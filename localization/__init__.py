"""Localization layer: scan messages, per-robot EKF and (later) cooperative fusion.

Imports neither ``fleetsim`` nor ``detector``; owns the message types that cross layers.
"""
from .scan import FUSED_BINS, HitKind, Mount, Scan, ScanTruth, fuse_scans

__all__ = ["FUSED_BINS", "HitKind", "Mount", "Scan", "ScanTruth", "fuse_scans"]
