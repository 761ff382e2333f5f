"""Every detector the command line offers is a ``fleetsim.core.detector.Detector`` whose
``info`` says what it needs and gives."""
import dataclasses

import numpy as np
import pytest

pytest.importorskip("torch")

from fleetsim.core.detector import Detector, DetectorInfo
from fleetsim.core.occupancy import OccupancyGrid
from fleetsim.detector import weights
from fleetsim.detector.model_kinds import MODELS
from fleetsim.data.evaluate import EvalSpec, build_detector

MAP = OccupancyGrid(np.zeros((40, 40), np.int8), 0.05, (-1.0, -1.0))


def _check(det) -> DetectorInfo:
    assert isinstance(det, Detector)
    info = det.info
    assert isinstance(info, DetectorInfo) and info.scans_per_input >= 1
    assert dataclasses.replace(info) == info           # valid: its checks pass again
    return info


@pytest.mark.parametrize("model", [n for n, k in MODELS.items() if k.robots])
@pytest.mark.parametrize("track", [False, True])
def test_every_robot_detector_of_the_cli_is_a_detector(model, track):
    det, metadata = build_detector(EvalSpec(model, track=track), MAP, 30.0)
    info = _check(det)
    assert info.classes and info.covariance in ("calibrated", "default")
    if metadata is not None:
        assert info.trained_preset == metadata["sim_preset"]
        assert info.trained_scan_hz == metadata.get("scan_hz")
    if model == "cls-points":
        assert info.needs_map and not info.multi_scan and info.trained_scan_hz == 10.0
        assert info.covariance == "calibrated"           # a calibration ships beside the weights
    if model == "geom":
        assert info.needs_map and not info.multi_scan and info.trained_preset is None
        assert not info.estimates_heading                 # its fit's heading is not reported
    if model in ("cls", "cls-ray"):
        assert info.recurrent and info.multi_scan and not info.needs_map
    det.reset()
    assert isinstance(det.step(np.full(720, np.inf), (0.0, 0.0, 0.0), 0.0), list)


@pytest.mark.parametrize("model", [n for n, k in MODELS.items() if not k.robots])
def test_the_dynamic_detectors_are_detectors_of_no_class(model):
    det, _ = build_detector(EvalSpec(model), MAP, 30.0)
    info = _check(det)
    assert info.classes == () and info.covariance is None
    assert info.needs_map == (model in ("dyn-map", "dif"))
    assert info.scans_per_input == (det.grid.k if model in ("dyn-stack", "dyn-lstm") else 1)
    assert info.recurrent == (model == "dyn-lstm")


def test_read_info_matches_the_loaded_detectors_info():
    from fleetsim.detector.grids.online import OnlineDetector
    from fleetsim.detector.points.detector import PointsDetector
    assert PointsDetector.read_info("shipped", "ekf") == PointsDetector.load("shipped", "ekf", occupancy=MAP).info
    assert PointsDetector.read_info("shipped", "ekf", refine=False).estimates_heading is False
    gated = OnlineDetector.read_info(weights.SHIPPED_DIR / "cls-pre-dyn-map-ekf.pt", "cls", "ekf")
    assert gated.needs_map and gated.recurrent and gated.trained_preset == "thesis"   # the DYN-MAP gate reads the map


@pytest.mark.parametrize("kind", ["oracle", "learned", "cls", "geom"])
def test_every_coop_detector_is_a_detector(kind):
    from fleetsim.coop.detectors import ScanDetectors, detector_info
    from fleetsim.coop.runner import make_world
    from fleetsim.coop.scenarios import scenario
    from fleetsim.data.scan_rate import trained_rate
    world = make_world(scenario("corridor"), 0)
    fleet = ScanDetectors(world, kind=kind, rng=np.random.default_rng(0))
    for det in fleet.detectors.values():
        info = _check(det)
        assert set(info.classes) >= {r.type.name for r in world.robots} or kind != "oracle"
    if kind == "oracle":
        assert info.covariance == "true" and not info.needs_map
        return
    assert detector_info(kind) == info                     # read without a world, as the runner does
    assert info.needs_map
    assert trained_rate(info) == (None if kind == "geom" else 10.0)
    assert info.multi_scan == (kind == "cls")
