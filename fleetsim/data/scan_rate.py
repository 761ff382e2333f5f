"""The scan rate a detector was trained at, and the rule that ties it to the world it runs in.

A weights file records the simulation preset it was trained at (metadata ``sim_preset``) and
its scan rate (``scan_hz``); a file without ``scan_hz`` gives its rate through its preset.
A detector whose input spans several scans (its info's ``multi_scan``: a scan stack, the
accumulated map, a recurrent state, or a gate with one) has learned how far things move
between two scans: at another rate it meets motion it was never trained on, so it runs only
at its trained rate unless the caller allows the mismatch explicitly. A single-scan detector (CLS-POINTS, geom)
runs at any rate. Either way the result records both rates (:func:`rate_record`).
"""
from __future__ import annotations

from fleetsim.core.errors import UsageError
from fleetsim.sim.config import preset

UNTRAINED_PRESET = "thesis"        # models without weights (geom, DIF) run the thesis protocol by default


def trained_scan_hz(metadata: dict | None) -> float | None:
    """The scan rate recorded in weights metadata (``scan_hz``, else its ``sim_preset``'s);
    None when neither is there (weights built in memory, geom, DIF)."""
    if not metadata:
        return None
    if metadata.get("scan_hz") is not None:
        return float(metadata["scan_hz"])
    name = metadata.get("sim_preset")
    return None if name is None else preset(name).scan_hz


def trained_preset(model: str, weights: str, localization: str) -> str:
    """The preset ``model``'s weights (``"shipped"`` or a file) were trained at:
    :data:`UNTRAINED_PRESET` for a model without weights or metadata without one."""
    from fleetsim.detector.model_kinds import MODELS
    if not MODELS[model].network:
        return UNTRAINED_PRESET
    from fleetsim.detector import weights as store
    blob = store.read(store.resolve(weights, model, localization))
    return blob.get("metadata", {}).get("sim_preset") or UNTRAINED_PRESET


BAG_RATE_TOLERANCE = 0.05     # a recorded stream's rate (median stamp step) may differ by 5% from the trained one


def trained_rate(info) -> float | None:
    """The scan rate a detector's weights were trained at, from its
    :class:`~fleetsim.core.detector.DetectorInfo`: the recorded ``trained_scan_hz``, else its
    ``trained_preset``'s rate; None for a detector without weights."""
    return trained_scan_hz({"scan_hz": info.trained_scan_hz, "sim_preset": info.trained_preset})


def check_scan_rate(detector, scan_hz: float | None, allow_mismatch: bool = False,
                    rel_tol: float = 1e-9, where: str = "this world scans") -> dict:
    """Refuse to run a multi-scan ``detector`` (a :class:`~fleetsim.core.detector.Detector`;
    ``info.multi_scan``) at ``scan_hz`` (None: unknown, nothing to check) when its weights
    were trained at another rate (relative difference above ``rel_tol``), unless
    ``allow_mismatch``; returns :func:`rate_record`."""
    info = detector.info
    trained = trained_rate(info)
    if (trained is not None and scan_hz is not None and abs(trained - scan_hz) > rel_tol * trained
            and info.multi_scan and not allow_mismatch):
        raise UsageError(f"the detector's weights were trained at {trained:g} Hz (preset "
                         f"{info.trained_preset!r}) and read several scans at a time; {where} at "
                         f"{scan_hz:.4g} Hz. Run it at {trained:g} Hz, or allow the mismatch explicitly "
                         "(--allow-rate-mismatch)")
    return rate_record(info, scan_hz)


def rate_record(info, scan_hz: float | None) -> dict:
    """``{"scan_hz": the world's (or the stream's), "trained_scan_hz": the weights' or None}``
    for a detector of :class:`~fleetsim.core.detector.DetectorInfo` ``info``."""
    return {"scan_hz": None if scan_hz is None else float(scan_hz), "trained_scan_hz": trained_rate(info)}


def trained_at(name: str) -> dict:
    """The weights metadata of training under preset ``name``: ``sim_preset`` and ``scan_hz``."""
    return {"sim_preset": name, "scan_hz": preset(name).scan_hz}


def recordings_trained_at(dirs) -> dict:
    """:func:`trained_at`'s keys for training on recordings: their presets and rate, read from
    their manifests; recordings of different scan rates are refused (one model, one rate)."""
    from fleetsim.detector.recording import Recording
    found = {}
    for d in dirs:
        m = Recording(d, verify=False).manifest
        found[str(d)] = (m["sim_config"]["preset"], float(m["scan_hz"]))
    rates = {hz for _, hz in found.values()}
    if len(rates) > 1:
        raise UsageError("--data: recordings of different scan rates cannot train one model: "
                         + ", ".join(f"{d} ({p}, {hz:g} Hz)" for d, (p, hz) in found.items()))
    presets = sorted({p for p, _ in found.values()})
    return {"sim_preset": presets[0] if len(presets) == 1 else "/".join(presets), "scan_hz": rates.pop()}
