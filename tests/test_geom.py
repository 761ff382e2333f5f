"""The geometric baseline on analytically ray-cast scans of known scenes."""
import numpy as np
import pytest

from fleetsim.detector import footprints, geom
from fleetsim.detector.featurizer import FUSED_ANGLES
from fleetsim.detector.grids.robot_grid import THESIS, GridConfig, points_to_pixels


def place(polygon, pose):
    """Polygon vertices (body frame) at pose (x, y, yaw) in the observer frame."""
    c, s = np.cos(pose[2]), np.sin(pose[2])
    return np.asarray(polygon, float) @ np.array([[c, s], [-s, c]]) + np.asarray(pose[:2], float)


def edges(vertices, closed=True):
    v = np.asarray(vertices, float)
    return np.stack([v, np.roll(v, -1, axis=0)] if closed else [v[:-1], v[1:]], axis=1)


def cast(segments, rng=None, noise_m=0.01, angles=FUSED_ANGLES, range_max=30.0):
    """Exact first-hit ranges from the origin against line segments (k, 2, 2), plus noise."""
    seg = np.concatenate(segments)
    u = np.c_[np.cos(angles), np.sin(angles)]
    a, e = seg[:, 0], seg[:, 1] - seg[:, 0]
    den = u[:, None, 0] * e[None, :, 1] - u[:, None, 1] * e[None, :, 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (a[:, 0] * e[:, 1] - a[:, 1] * e[:, 0])[None] / den
        t = (a[None, :, 0] * u[:, None, 1] - a[None, :, 1] * u[:, None, 0]) / den
    r = np.min(np.where((np.abs(den) > 1e-12) & (s > 0) & (t >= 0) & (t <= 1), s, np.inf), axis=1)
    if rng is not None:
        r = r + noise_m * rng.standard_normal(len(r))
    return np.where(r > range_max, np.inf, r)


ROOM = edges([[-4.0, -3.5], [5.0, -3.5], [5.0, 4.0], [-4.0, 4.0]])


# Views where the shape is unambiguous: the D's arc, the rectangle's long side or a corner.
@pytest.mark.parametrize("shape, pose", [
    (footprints.COB, (1.5, -1.0, np.pi)), (footprints.COB, (-2.0, 2.5, -0.9)), (footprints.COB, (0.2, 3.0, -1.2)),
    (footprints.RAW, (2.5, 1.0, 1.2)), (footprints.RAW, (0.0, -2.5, 0.0)), (footprints.RAW, (-3.0, -1.0, 2.2)),
])
def test_robots_are_found_and_classified_at_their_centres(shape, pose):
    rng = np.random.default_rng(3)
    r = cast([ROOM, edges(place(shape.polygon, pose))], rng)
    dets = geom.detect(r, stamp=2.0, observer="raw_1")
    assert len(dets) == 1, [(d.cls, d.xy) for d in dets]
    d = dets[0]
    assert d.cls == shape.name and np.hypot(*(d.xy - pose[:2])) < 0.03
    assert d.confidence >= 0.9 and d.problem() is None and d.frame_id == "raw_1/base_link"


def test_a_round_robot_is_a_cob_and_two_robots_are_two_detections():
    rng = np.random.default_rng(4)
    r = cast([ROOM, edges(place(footprints.circle(0.3, 64), (1.8, -1.2, 0.0))),
              edges(place(footprints.RAW.polygon, (-1.5, 2.0, 1.0)))], rng)
    dets = sorted(geom.detect(r), key=lambda d: d.cls)
    assert [d.cls for d in dets] == ["cob", "raw"]
    np.testing.assert_allclose(dets[0].xy, [1.8, -1.2], atol=0.03)
    np.testing.assert_allclose(dets[1].xy, [-1.5, 2.0], atol=0.03)


def test_seen_from_behind_a_cob_gives_half_a_cob_and_half_a_rectangle():
    # The D's flat back and the rectangle's short end are the same 0.6 m line (a known
    # limit): one hypothesis per class, confidence 1/2 each, each footprint on the line.
    dets = geom.detect(cast([edges(place(footprints.COB.polygon, (3.0, 0.0, 0.0)))], np.random.default_rng(0)))
    by = {d.cls: d for d in dets}
    assert len(dets) == 2 and set(by) == {"cob", "raw"}
    assert all(d.confidence == pytest.approx(0.5) for d in dets)
    np.testing.assert_allclose(by["cob"].xy, [3.0, 0.0], atol=0.02)
    np.testing.assert_allclose(by["raw"].xy, [3.0 - 0.22 + 0.5, 0.0], atol=0.02)   # back at 2.78 m


def test_walls_and_room_corners_are_not_robots():
    rng = np.random.default_rng(5)
    assert geom.detect(cast([ROOM], rng)) == []
    wall = edges([[3.0, -4.0], [3.0, 4.0]], closed=False)
    corner = edges([[1.0, 3.0], [2.0, 1.0], [5.0, 1.0]], closed=False)
    assert geom.detect(cast([wall, corner], rng)) == []


def test_a_mapped_box_is_dropped_with_the_static_crop():
    box = place(footprints.RAW.polygon, (2.0, 1.0, 1.3))
    r = cast([ROOM, edges(box)], np.random.default_rng(6))
    assert [d.cls for d in geom.detect(r)] == ["raw"]
    crop = np.zeros((224, 224), np.uint8)                       # the box is in the map
    outline = np.concatenate([np.linspace(a, b, 50) for a, b in edges(box)])
    rc = points_to_pixels(outline, THESIS)
    crop[rc[:, 0], rc[:, 1]] = 1
    assert geom.detect(r, static_crop=crop) == []
    with pytest.raises(ValueError, match="static_crop must have shape"):
        geom.detect(r, static_crop=np.zeros((10, 10)))


def test_detections_outside_the_grid_are_dropped_unless_no_grid():
    r = cast([edges(place(footprints.RAW.polygon, (1.5, 0.0, 0.3)))], np.random.default_rng(7))
    assert geom.detect(r, grid=GridConfig(size_px=40)) == []          # +-1 m
    assert len(geom.detect(r, grid=None)) == 1


def test_segments_break_at_jumps_and_bridge_short_gaps():
    r = np.full(720, np.inf)
    r[100:110] = 2.0
    r[110:112] = np.nan                                    # two missing beams: bridged
    r[112:120] = 2.0
    r[120:130] = 3.0                                       # 1 m jump: a new segment
    r[715:] = r[:5] = 1.0                                  # wraps around the sweep's start
    segs = geom.segment_scan(r)
    assert sorted(len(s) for s in segs) == [10, 10, 18]
    wrap = next(s for s in segs if len(s) == 10 and s[0] == 715)
    assert wrap.tolist() == list(range(715, 720)) + list(range(5))


def test_bad_input_is_rejected_by_name():
    with pytest.raises(ValueError, match="ranges must be 1-D and match angles"):
        geom.detect(np.zeros(10))
    r = np.full(720, np.inf)
    r[3] = -1.0
    with pytest.raises(ValueError, match="negative finite range"):
        geom.detect(r)
    with pytest.raises(ValueError, match="must be convex"):
        footprints.RobotShape("star", ((1, 0), (0.1, 0.1), (0, 1), (-1, 0), (0, -1)))
    with pytest.raises(ValueError, match="centre .* must lie inside"):
        footprints.RobotShape("off", ((1, 1), (2, 1), (2, 2), (1, 2)))
    with pytest.raises(ValueError, match="GeomConfig.tol_m"):
        geom.GeomConfig(tol_m=0.0)
    with pytest.raises(ValueError, match="GeomConfig.tie_margin"):
        geom.GeomConfig(tie_margin=1.5)
    assert footprints.RobotShape("cw", footprints.rectangle(1.0, 0.6)[::-1]).polygon == footprints.RAW.polygon
