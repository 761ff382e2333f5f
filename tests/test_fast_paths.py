"""Each fast path of a step against a plain reference: the same numbers, bit for bit
where the reference does the same arithmetic (fusion, binning, culling, association)."""
import dataclasses
import math

import numpy as np
import pytest

from fleetsim import World
from fleetsim.envs.observations import _scan_fields
from fleetsim.sim.localizer import _count_correct
from fleetsim.sim.raycast import DynamicGeometry, StaticIndex, cast, cast_sweeps
from fleetsim.sim.scanner import Rays
from fleetsim.core.scan import Mount, Scan, ScanTruth
from fleetsim.localization import fuse_scans
from fleetsim.localization.association import _associate_kernel, _candidates, _landmark_grid, _match, _unique_pairs
from fleetsim.localization.ekf_kernels import _range_bearing
from fleetsim.localization.fusion import _bin, _exact_bin, FILL_MAX_BINS, FILL_MAX_GAP_M

from conftest import box_room


# ------------------------------------------------------------------------------ fusion --
def _reference_fusion(scans, mounts, n_bins):
    """The fusion rule of :func:`fuse_scans` as plain Python loops (math module)."""
    binw = 2 * math.pi / n_bins
    best = [math.inf] * n_bins
    src = [None] * n_bins
    noret = [False] * n_bins

    def to_bin(x, y):
        return int(round((math.atan2(y, x) + math.pi) / binw)) % n_bins

    for k, (s, m) in enumerate(zip(scans, mounts)):
        prev = None
        for i, r in enumerate(np.asarray(s.ranges, np.float64).tolist()):
            a = (s.angle_min + m.yaw) + i * s.angle_increment
            r = s.range_min if r == -math.inf else r
            if math.isnan(r):
                prev = None
                continue
            if r == math.inf:
                noret[to_bin(m.x + s.range_max * math.cos(a), m.y + s.range_max * math.sin(a))] = True
                prev = None
                continue
            px, py = m.x + r * math.cos(a), m.y + r * math.sin(a)
            b = to_bin(px, py)
            rr = math.sqrt(px * px + py * py)
            if rr < best[b]:
                best[b], src[b] = rr, (k, i)
            if prev is not None:
                qx, qy, qb = prev
                step = (b - qb + n_bins // 2) % n_bins - n_bins // 2
                ex, ey = px - qx, py - qy
                if 2 <= abs(step) <= FILL_MAX_BINS and ex * ex + ey * ey <= FILL_MAX_GAP_M ** 2:
                    sign = 1 if step > 0 else -1
                    for q in range(1, abs(step)):
                        fb = (qb + sign * q) % n_bins
                        phi = -math.pi + fb * binw
                        den = math.cos(phi) * ey - math.sin(phi) * ex
                        if den != 0.0:
                            t = (qx * ey - qy * ex) / den
                            if 0.0 < t < best[fb]:
                                best[fb], src[fb] = t, (k, i - 1)
            prev = (px, py, b)
    out = [best[b] if src[b] else (math.inf if noret[b] else math.nan) for b in range(n_bins)]
    return np.array(out, np.float32), src


def test_fusion_equals_the_plain_rule_on_real_scans():
    w = World(box_room(obstacles=[{"type": "circle", "center": [3, 3], "radius": 0.3},
                                  {"type": "box", "center": [7, 5], "size": [0.2, 0.2]}]),
              ("cob", "raw", "agv"), seed=2)
    for _ in range(3):
        for obs in w.step().values():
            fused, truth = fuse_scans(list(obs.scans), list(obs.mounts), "base", list(obs.truths))
            ref, src = _reference_fusion(obs.scans, obs.mounts, 720)
            np.testing.assert_array_equal(fused.ranges, ref)
            won = [(b, ks) for b, ks in enumerate(src) if ks]
            assert all(truth.object[b] == obs.truths[k].object[i] for b, (k, i) in won)
            assert all(truth.object[b] == -1 for b, ks in enumerate(src) if not ks)


def test_fusion_of_returns_on_the_bin_edges():
    # Beams aimed at the bin edges from an offset mount: the walk must defer to atan2.
    n = 720
    binw = 2 * np.pi / n
    rng = np.random.default_rng(0)
    s = Scan("a", 0.0, -np.pi + 0.5 * binw, binw, rng.uniform(0.2, 5.0, n - 1).astype(np.float32), 0.05, 30.0)
    for mount in (Mount(0.0, 0.0, 0.0), Mount(0.2, -0.1, 0.3)):
        fused, _ = fuse_scans([s], [mount], "base")
        np.testing.assert_array_equal(fused.ranges, _reference_fusion([s], [mount], n)[0])


def test_bin_walk_equals_atan2():
    n = 720
    binw = 2 * np.pi / n
    phi = -np.pi + np.arange(n) * binw
    bins = np.stack([np.cos(phi), np.sin(phi), np.cos(phi - binw / 2), np.sin(phi - binw / 2)], axis=1)
    rng = np.random.default_rng(3)
    angles = np.concatenate([rng.uniform(-np.pi, np.pi, 4000), phi - binw / 2, phi + binw / 2,
                             [-np.pi, np.pi, np.nextafter(np.pi, 0)]])
    r = rng.uniform(0.01, 40, len(angles))
    for a, ri in zip(angles, r):
        x, y = ri * np.cos(a), ri * np.sin(a)
        exact = _exact_bin(x, y, binw, n)
        for guess in (exact, (exact + 3) % n, (exact - 5) % n, (exact + 360) % n):
            assert _bin(x, y, math.hypot(x, y), guess, bins, binw, n) == exact


# ---------------------------------------------------------------------------- raycast --
def _no_culling(index: StaticIndex) -> StaticIndex:
    bound = index.part_bound.copy()
    bound[:, 2] = np.inf
    return dataclasses.replace(index, part_bound=bound)


@pytest.mark.parametrize("cell", [0.3, 1.0, 2.5])
def test_bounding_circle_culling_changes_no_hit(cell):
    rng = np.random.default_rng(11)
    boxes = []
    for c in rng.uniform(-8, 8, (150, 2)):
        size, yaw = rng.uniform(0.05, 0.6, 2), rng.uniform(-np.pi, np.pi)
        local = 0.5 * np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]]) * size
        rot = np.array([[np.cos(yaw), np.sin(yaw)], [-np.sin(yaw), np.cos(yaw)]])
        boxes.append(local @ rot + c)
    wall = np.array([[-10.0, -10], [10, -10], [10, 10], [-10, 10]])
    polys = boxes + [wall]
    segs = np.vstack([np.hstack([p, np.roll(p, -1, axis=0)]) for p in polys])
    obj = np.repeat(np.arange(len(polys)), [len(p) for p in polys])
    index = StaticIndex.build(segs, obj, np.zeros((0, 3)), [], cell=cell)
    assert np.isfinite(index.part_bound[:, 2]).sum() >= 100        # the small boxes are culled
    reference = _no_culling(index)
    heights = rng.uniform(0.1, 2.0, len(polys))
    n = 3000
    o = rng.uniform(-9, 9, (n, 2))
    args = (o[:, 0], o[:, 1], rng.uniform(-np.pi, np.pi, n), np.full(n, 0.3), rng.normal(0, 0.02, n),
            np.full(n, -1), 30.0)
    t1, obj1 = cast(index, DynamicGeometry.empty(), heights, *args)
    t2, obj2 = cast(reference, DynamicGeometry.empty(), heights, *args)
    np.testing.assert_array_equal(obj1, obj2)
    np.testing.assert_array_equal(t1, t2)


def _crowd(rng, n_movers, half_m):
    """Random movers (boxes and discs, radii 0.2-0.8 m) in a square of side 2 * half_m."""
    segs, circles, seg_range, circ_range, bound = [], [], [], [], []
    for o in range(n_movers):
        c, r = rng.uniform(-half_m, half_m, 2), rng.uniform(0.2, 0.8)
        seg_range.append((len(segs), len(segs) + (4 if o % 2 else 0)))
        circ_range.append((len(circles), len(circles) + (0 if o % 2 else 1)))
        if o % 2:
            corners = c + r / np.sqrt(2) * np.array([[-1, -1], [1, -1], [1, 1], [-1, 1]])
            segs += [(*corners[k], *corners[(k + 1) % 4]) for k in range(4)]
        else:
            circles.append((*c, r))
        bound.append((*c, r + 1e-9))
    return DynamicGeometry(np.array(segs).reshape(-1, 4), np.array(circles).reshape(-1, 3),
                           np.arange(1, n_movers + 1, dtype=np.int32), np.array(bound),
                           np.array(seg_range, np.int64), np.array(circ_range, np.int64))


@pytest.mark.parametrize("lag", [0.0, 1e-3])          # 1e-3: a motion-distorted sweep (moving origin)
def test_mover_culling_changes_no_sweep(lag):
    """Sweeps through a crowd of movers with and without the per-scanner mover culling:
    the same ranges and hit ids, bit for bit (270° and 360° sweeps, origins inside movers,
    short and long ranges, tilted planes, own-robot exclusion)."""
    rng = np.random.default_rng(5)
    index = StaticIndex.build(np.array([[-30.0, -30, 30, -30], [30, -30, 30, 30], [30, 30, -30, 30],
                                        [-30, 30, -30, -30]]), [0, 0, 0, 0], np.zeros((0, 3)), [])
    dyn = _crowd(rng, 400, 25.0)
    heights = np.concatenate([[2.0], rng.uniform(0.1, 2.0, 400)])
    s = 300
    p1 = np.column_stack([rng.uniform(-26, 26, (s, 2)), rng.uniform(-np.pi, np.pi, s)])
    p1[:20, :2] = dyn.bound[:20, :2] + rng.normal(0, 0.1, (20, 2))     # scanners inside a mover
    p0 = p1 - np.column_stack([rng.normal(0, 0.1, (s, 2)), rng.normal(0, 0.05, s)])
    full = np.arange(s) % 2 == 0
    beams = np.where(full, 720, 541)
    rays = Rays(p0, p1, np.column_stack([rng.uniform(-0.4, 0.4, (s, 2)), rng.uniform(-np.pi, np.pi, s),
                                         np.full(s, 0.2)]),
                np.column_stack([rng.normal(0, 0.01, s), rng.normal(0, 0.01, s)]) * (np.arange(s) % 3 == 0)[:, None],
                np.where(np.arange(s) % 5 == 0, rng.integers(1, 401, s), -1).astype(np.int32),
                np.concatenate([[0], np.cumsum(beams)]).astype(np.int64),
                np.where(full, -np.pi, np.radians(-135.0)), np.where(full, 2 * np.pi / 720, np.radians(0.5)),
                np.full(s, lag), np.where(np.arange(s) % 4 == 0, 5.0, 29.5))
    t1, obj1 = cast_sweeps(index, dyn, heights, rays, cull_movers=True)
    t2, obj2 = cast_sweeps(index, dyn, heights, rays, cull_movers=False)
    assert (obj1 > 0).mean() > 0.5                        # most beams end on a mover
    np.testing.assert_array_equal(obj1, obj2)
    np.testing.assert_array_equal(t1, t2)


def test_cell_runs_list_exactly_the_cells_segments():
    w = World("warehouse", ("cob",), seed=0)
    index = w.static_index
    runs = np.diff(index.run_start)
    assert runs.sum() == len(index.run_part) and np.all(index.run_segs[:, 1] > index.run_segs[:, 0])
    seg_part = np.concatenate([[0], np.cumsum(index.seg_obj[1:] != index.seg_obj[:-1])])
    for q in range(len(index.run_part)):
        assert np.all(seg_part[index.run_segs[q, 0]:index.run_segs[q, 1]] == index.run_part[q])


# ------------------------------------------------------------------------------- EKF ----
def _one_cell_grid(lm_xy):
    return (lm_xy.min(axis=0), 1e9, 1, 1, np.array([0, len(lm_xy)], np.int64), np.arange(len(lm_xy), dtype=np.int64))


@pytest.mark.parametrize("pose_std", [0.01, 0.3, 5.0])          # 5 m: a window past the brute-force limit
def test_landmark_grid_association_equals_brute_force(pose_std):
    rng = np.random.default_rng(5)
    lm_xy = np.round(rng.uniform(0, 40, (1500, 2)), 1)             # rounded: equal d² ties happen
    lm_kind = rng.integers(0, 2, 1500).astype(np.int8)
    x = np.array([20.0, 15.0, 0.4])
    P = np.diag([pose_std ** 2, pose_std ** 2, (pose_std / 10) ** 2])
    c, s = np.cos(x[2]), np.sin(x[2])
    picks = rng.integers(0, 1500, 60)
    world_xy = lm_xy[picks] + rng.normal(0, 0.05, (60, 2))
    d = world_xy - x[:2]
    fxy = np.stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]], axis=1)
    fcov = np.tile(np.eye(2) * 1e-3, (60, 1, 1))
    z, R = _range_bearing(fxy, fcov)
    near = _associate_kernel(x, P, fxy, lm_kind[picks], z, R, lm_xy, lm_kind, *_landmark_grid(lm_xy), 9.21, 4.0)
    brute = _associate_kernel(x, P, fxy, lm_kind[picks], z, R, lm_xy, lm_kind, *_one_cell_grid(lm_xy), 9.21, 4.0)
    for a, b in zip(near, brute):
        np.testing.assert_array_equal(a, b)
    if pose_std < 1:
        assert np.sum(near[2] == 0) > 10           # accepted pairs, not only gated or ambiguous ones
    else:
        assert _candidates(*fxy[0], 3 * 7.1, *_landmark_grid(lm_xy), np.empty(1500, np.int64)) == -1


def test_match_selects_the_closest_features_and_stacks_them():
    rng = np.random.default_rng(8)
    lm_xy = rng.uniform(-10, 10, (200, 2))
    lm_kind = np.zeros(200, np.int8)
    x = np.zeros(3)
    P = np.diag([1e-4, 1e-4, 1e-5])
    fxy = lm_xy[:40] + rng.normal(0, 0.01, (40, 2))
    fcov = np.tile(np.eye(2) * 1e-4, (40, 1, 1))
    kind = np.zeros(40, np.int8)
    pairs, gated, ambiguous, z, R, lm = _match(x, P, fxy, fcov, kind, lm_xy, lm_kind, *_landmark_grid(lm_xy),
                                               9.21, 4.0, 12.0, 16)
    # The old selection, in numpy: within range, then the 16 closest (stable), in index order.
    z_all, R_all = _range_bearing(fxy, fcov)
    use = np.flatnonzero(z_all[:, 0] <= 12.0)
    use = np.sort(use[np.argsort(z_all[use, 0], kind="stable")[:16]])
    best_l, best_d2, status = _associate_kernel(x, P, fxy[use], kind[use], z_all[use], R_all[use], lm_xy,
                                                lm_kind, *_one_cell_grid(lm_xy), 9.21, 4.0)
    ref_pairs, dup = _unique_pairs(use, best_l, best_d2, status)
    np.testing.assert_array_equal(pairs, ref_pairs)
    assert gated == np.sum(status == 1) and ambiguous == np.sum(status == 2) + dup
    np.testing.assert_array_equal(z, z_all[pairs[:, 0]].ravel())
    np.testing.assert_array_equal(lm, lm_xy[pairs[:, 1]])
    k = len(pairs)
    assert R.shape == (2 * k, 2 * k) and np.array_equal(R[2:4, 2:4], R_all[pairs[1, 0]])
    assert np.count_nonzero(R) == np.count_nonzero(R_all[pairs[:, 0]])
    assert 10 <= k <= 16


def test_range_bearing_covariance_is_j_cov_jt():
    rng = np.random.default_rng(2)
    xy = rng.uniform(-10, 10, (500, 2))
    a = rng.normal(0, 0.05, (500, 2, 2))
    cov = a @ a.transpose(0, 2, 1)
    z, R = _range_bearing(xy, cov)
    q = np.sum(xy ** 2, axis=1)
    r = np.sqrt(q)
    J = np.stack([np.stack([xy[:, 0] / r, xy[:, 1] / r], 1), np.stack([-xy[:, 1] / q, xy[:, 0] / q], 1)], 1)
    np.testing.assert_allclose(R, J @ cov @ J.transpose(0, 2, 1), rtol=1e-13, atol=1e-18)
    np.testing.assert_array_equal(z[:, 0], r)


def test_count_correct_equals_the_array_rule():
    rng = np.random.default_rng(4)
    objects = tuple(rng.integers(-1, 5, 541).astype(np.int32) for _ in range(3))
    scan = rng.integers(0, 3, 30)
    lo = rng.integers(0, 530, 30)
    beams = np.stack([lo, lo + rng.integers(0, 10, 30)], axis=1)
    entry = rng.integers(0, 5, 20)
    pairs = np.stack([np.arange(30), rng.integers(0, 20, 30)], axis=1)
    flat = np.concatenate(objects)
    idx = 541 * scan[:, None] + np.stack([beams[:, 0], beams.sum(axis=1) // 2, beams[:, 1]], axis=1)
    expected = int(np.sum(np.sum(flat[idx] == entry[pairs[:, 1]][:, None], axis=1) >= 2))
    assert _count_correct(pairs, scan, beams, objects, entry) == expected > 0


# ----------------------------------------------------------------------- observations --
@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_scan_fields_equal_the_array_rule(dtype):
    r = np.random.default_rng(0).uniform(0, 35, 720).astype(dtype)
    r[::7], r[3::11], r[5::13] = np.inf, np.nan, -np.inf
    range_max = 30.29
    scan, valid = _scan_fields(r, r.dtype.type(range_max))
    ok = np.isfinite(r)
    expected = np.where(np.isneginf(r), 0.0, np.where(ok, np.minimum(r, range_max), range_max)).astype(np.float32)
    np.testing.assert_array_equal(scan, expected)
    np.testing.assert_array_equal(valid, ok.astype(np.int8))
    assert scan.dtype == np.float32 and valid.dtype == np.int8


def test_fused_truth_without_truths():
    s = Scan("a", 0.0, -1.0, 0.01, np.ones(100, np.float32), 0.0, 30.0)
    fused, truth = fuse_scans([s], [Mount(0, 0, 0)], "base")
    assert truth is None and np.isfinite(fused.ranges).sum() >= 100
    _, truth = fuse_scans([s], [Mount(0, 0, 0)], "base",
                          [ScanTruth("a", 0.0, np.ones(100, np.int8), np.arange(100, dtype=np.int32))])
    assert set(truth.object[truth.object >= 0]) <= set(range(100)) and np.all(truth.kind[truth.object >= 0] == 1)
