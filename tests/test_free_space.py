"""fleetsim.detector.free_space: hypotheses the scan sees through, and the online detector's use of it."""
import numpy as np
import pytest
import torch

from fleetsim.detector import nets
from fleetsim.detector.free_space import CORE_RADIUS_M, seen_through
from fleetsim.detector.grids.robot_grid import THESIS
from fleetsim.detector.inputs import FUSED_ANGLES
from fleetsim.detector.grids.online import OnlineDetector
from fleetsim.core.messages import RelativeDetection
from fleetsim.core.scan import Scan


def _room(radius=5.0):
    """A round room of ``radius`` around the sensor; a robot's near face 2.7 m ahead (its
    centre 3.0 m ahead), 0.3 m wide seen from the sensor."""
    r = np.full(720, radius)
    robot = np.abs(FUSED_ANGLES) <= np.arctan2(0.3, 2.7)
    r[robot] = 2.7
    return r


def test_free_space_phantoms_are_seen_through_robots_and_walls_are_not():
    xy = [[3.0, 0.0],      # the robot's centre: its near face stops the beams first
          [2.0, 2.0],      # in the open room: every beam passes beyond it
          [0.0, -5.3],     # behind the wall
          [3.0, 0.25]]     # beside the centre by more than the core, some beams still on the robot
    np.testing.assert_array_equal(seen_through(xy, _room(), FUSED_ANGLES), [False, True, False, False])


def test_one_beam_stopped_in_front_keeps_a_hypothesis_and_special_ranges_mean_what_rep117_says():
    r = np.full(720, np.inf)                     # nothing within range anywhere: free space
    assert seen_through([[2.0, 0.0]], r, FUSED_ANGLES).tolist() == [True]
    r[360] = 1.9                                 # one beam at bearing 0 stopped 0.1 m in front
    assert seen_through([[2.0, 0.0]], r, FUSED_ANGLES).tolist() == [False]
    r[360] = -np.inf                             # closer than range_min is a return too
    assert seen_through([[2.0, 0.0]], r, FUSED_ANGLES).tolist() == [False]
    r[:] = np.nan                                # not measured: no evidence either way
    assert seen_through([[2.0, 0.0]], r, FUSED_ANGLES).tolist() == [False]
    # at the sensor itself (a self-detection) the test does not apply
    assert seen_through([[0.5 * CORE_RADIUS_M, 0.0]], np.full(720, np.inf), FUSED_ANGLES).tolist() == [False]


def test_the_window_is_the_cores_angular_extent():
    """A beam just outside the core's extent does not count; one just inside does."""
    d = 4.0
    half = np.arcsin(CORE_RADIUS_M / d)
    for angle, kept in ((0.95 * half, True), (1.05 * half, False)):
        r = np.full(720, np.inf)
        r[np.argmin(np.abs(FUSED_ANGLES - angle))] = 3.9
        assert seen_through([[d, 0.0]], r, FUSED_ANGLES).tolist() == [not kept]


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="720 ranges for 719 bearings"):
        seen_through([[1.0, 0.0]], np.ones(720), FUSED_ANGLES[:-1])
    with pytest.raises(ValueError, match="core_radius_m"):
        seen_through([[1.0, 0.0]], np.ones(720), FUSED_ANGLES, core_radius_m=0.0)


def test_online_detector_drops_what_the_scan_sees_through_only_when_asked():
    torch.manual_seed(0)
    scan = Scan("cob_0/base_link", 0.0, -np.pi, 2 * np.pi / 720, _room().astype(np.float32), 0.05, 30.0)
    robot = RelativeDetection("raw", [3.0, 0.0], np.eye(2) * 0.01, 0.9, 0.0)
    phantom = RelativeDetection("raw", [2.0, 2.0], np.eye(2) * 0.01, 0.9, 0.0)
    for free_space, kept in ((False, [robot, phantom]), (True, [robot])):
        det = OnlineDetector(nets.build("cls", "fast"), THESIS, free_space=free_space)
        det.hypotheses = lambda probs, stamp, corrected=True: [robot, phantom]
        assert det.step(scan, np.zeros(3)) == kept
        assert det.last_seen_through == ([phantom] if free_space else [])


def test_the_scan_is_checked_where_the_clusters_are_before_the_calibration_moves_them():
    """A classifier that places robots on their near face (calibrated bias -0.3 m radial):
    the check reads the scan at the clusters' own centroids — a phantom just in front of a
    wall is seen through there, though its corrected position lies behind the wall — and
    what it returns, kept or seen through, is corrected."""
    from fleetsim.detector.calibration import Calibration
    scan = Scan("cob_0/base_link", 0.0, -np.pi, 2 * np.pi / 720, _room().astype(np.float32), 0.05, 30.0)
    cal = Calibration(1.0, {"raw": np.eye(2)[None] * 0.01}, bias_rt={"raw": [[-0.3, 0.0]]})
    near_face = RelativeDetection("raw", [2.75, 0.0], np.eye(2) * 0.01, 0.9, 0.0)
    at_wall = RelativeDetection("raw", [0.0, 4.95], np.eye(2) * 0.01, 0.9, 0.0)

    def hypotheses(probs, stamp, corrected=True):
        return [RelativeDetection(h.cls, cal.correct(h.cls, h.xy)[0] if corrected else h.xy, h.covariance,
                                  h.confidence, stamp) for h in (near_face, at_wall)]

    det = OnlineDetector(nets.build("cls", "fast"), THESIS, free_space=True, calibration=cal)
    det.hypotheses = hypotheses
    (kept,) = det.step(scan, np.zeros(3))
    np.testing.assert_allclose(kept.xy, [3.05, 0.0], atol=1e-12)
    (through,) = det.last_seen_through
    np.testing.assert_allclose(through.xy, [0.0, 5.25], atol=1e-12)
    assert not seen_through([through.xy], scan.ranges, FUSED_ANGLES)[0]      # where it was moved to
