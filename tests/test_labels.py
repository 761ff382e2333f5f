"""Labels and examples: motion flags, class discs, robot-only masks, truth isolation."""
import numpy as np
import pytest

from fleetsim.detector import labels
from fleetsim.detector.featurizer import Featurizer, StreamInfo
from fleetsim.detector.grids.robot_grid import THESIS, GridConfig, points_to_pixels
from fleetsim.detector.recording import Recording
from fleetsim.data.record import RecordSpec, record


def test_motion_flags_semi_and_fully():
    T = 40
    xy = np.zeros((T, 2, 2))
    xy[5:, 1, 0] = 0.1                     # mover 1 jumps 0.1 m at step 5, then stands
    semi, fully = labels.motion_flags(xy, k=10, threshold_m=0.05)
    assert not semi[:, 0].any() and not fully[:, 0].any()
    # The move (between steps 4 and 5) lies within the last 10 periods for steps 5..14.
    assert semi[5:15, 1].all() and not semi[15:, 1].any() and not semi[:5, 1].any()
    assert fully[5:, 1].all() and not fully[:5, 1].any()


def test_class_targets_are_one_hot_discs():
    cfg = GridConfig()
    y = labels.class_targets(np.array([[1.0, 0.5], [-2.0, -1.0]]), np.array([1, 2]), cfg)
    assert y.shape == (3, 224, 224) and y.dtype == np.uint8
    np.testing.assert_array_equal(y.sum(axis=0), 1)
    area = np.pi * 0.3 ** 2 / 0.05 ** 2
    assert abs(int(y[1].sum()) - area) < 0.1 * area and abs(int(y[2].sum()) - area) < 0.1 * area
    r, c = points_to_pixels(np.array([[1.0, 0.5]]), cfg)[0]
    assert y[1, r, c] == 1 and y[0, r, c] == 0
    with pytest.raises(ValueError, match="outside"):
        labels.class_targets(np.zeros((1, 2)), np.array([3]), cfg)


def test_robots_in_frame_uses_the_given_pose():
    poses = np.array([[2.0, 1.0, 0.0], [5.0, 1.0, 0.0], [3.0, 3.0, 0.0]])
    movers = np.array([7, 8, 9])
    types = np.array([""] * 7 + ["agv", "cob", "raw"])
    xy, ch, ids = labels.robots_in_frame(poses, movers, types, np.array([2.0, 1.0, 0.0]), exclude=7)
    np.testing.assert_allclose(xy, [[3.0, 0.0], [1.0, 2.0]])
    assert ch.tolist() == [1, 2] and ids.tolist() == [8, 9]
    shifted, _, _ = labels.robots_in_frame(poses, movers, types, np.array([2.1, 1.0, 0.0]), exclude=7)
    np.testing.assert_allclose(shifted, xy - [0.1, 0.0])


@pytest.fixture(scope="module")
def recording(tmp_path_factory):
    out = tmp_path_factory.mktemp("lab") / "rec"
    record(RecordSpec.of_variant("MR+DYN-OBJ", minutes=0.1, seed=2), out, progress=False)
    return Recording(out)


def _featurize(rec, localization="grt", inputs=("binary", "raytraced", "accumulated"), shuffle=None):
    info = StreamInfo.from_manifest(rec.manifest, rec.occupancy())
    f = Featurizer(info, THESIS, localization)
    out = []
    rng = np.random.default_rng(0)
    for k, s in enumerate(rec.samples()):
        if shuffle:
            s = dict(s)
            for key in ("fused_object", "fused_kind", "hit_object", "hit_kind"):
                s[key] = rng.permutation(s[key].ravel()).reshape(s[key].shape)
        f.push({**s, "episode_start": k == 0})
        out.append((f.inputs(inputs), f.targets(("semi_pixels", "fully_pixels", "classes", "robot_points"))))
    return out


def test_streaming_flags_equal_the_batch_reference(recording):
    a = recording.arrays()
    semi, fully = labels.motion_flags(a["mover_poses"], k=10)
    info = StreamInfo.from_manifest(recording.manifest)
    f = Featurizer(info)
    for k, s in enumerate(recording.samples()):
        f.push({**s, "episode_start": k == 0})
        expect = labels.object_lookup(len(info.object_kind), info.movers, semi[k])
        np.testing.assert_array_equal(f._dynamic_objects(semi=True), expect)
        np.testing.assert_array_equal(f.ever_moved, fully[k])


def test_targets_mark_moving_robots_and_class_discs(recording):
    examples = _featurize(recording)
    semi_pixels = sum(int(t["semi_pixels"].sum()) for _, t in examples)
    assert semi_pixels > 50
    for x, t in examples:
        assert np.all(t["semi_pixels"] <= x["binary"])          # labels only on the current scan's hits
        assert np.all(t["robot_points"] <= x["binary"])
        np.testing.assert_array_equal(t["classes"].sum(axis=0), 1)
    assert any(t["classes"][1:].any() for _, t in examples)


def test_ground_truth_never_reaches_an_input(recording):
    clean = _featurize(recording)
    shuffled = _featurize(recording, shuffle=True)
    for (x1, t1), (x2, t2) in zip(clean, shuffled):
        for k in x1:
            np.testing.assert_array_equal(x1[k], x2[k])
    assert any(not np.array_equal(t1["semi_pixels"], t2["semi_pixels"]) for (_, t1), (_, t2) in zip(clean, shuffled))


def test_ekf_targets_carry_the_ego_estimate(recording):
    grt = _featurize(recording, "grt", inputs=("accumulated",))
    ekf = _featurize(recording, "ekf", inputs=("accumulated",))
    assert any(not np.array_equal(a["accumulated"], b["accumulated"]) for (a, _), (b, _) in zip(grt, ekf))
