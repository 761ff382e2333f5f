"""fleetsim.detector.grids.online.OnlineDetector and fleetsim eval: the online path equals the training path,
never reads truth, and refuses what it must."""
import itertools

import numpy as np
import pytest
import torch

from fleetsim.detector import nets, weights
from fleetsim.detector.featurizer import Featurizer, StreamInfo
from fleetsim.detector.grids.robot_grid import THESIS
from fleetsim.detector.grids.online import OnlineDetector, gate_path
from fleetsim.data.stream import stream
from fleetsim.data.evaluate import EvalSpec, check_unseen, evaluate
from fleetsim.sim.episode import Episode
from fleetsim.data.record import RecordSpec, make_world
from fleetsim.core.scan import Scan
from fleetsim.core.occupancy import OccupancyGrid


@pytest.fixture(scope="module")
def samples():
    return list(itertools.islice(stream(11, 0, steps_per_room=12), 12))


def _info(s):
    return StreamInfo(np.asarray(s["movers"]), np.asarray(s["object_kind"]), np.asarray(s["object_robot_type"]),
                      int(s["ego"]), occupancy=s["occupancy"])


def _scan(ranges, stamp=0.0):
    return Scan("agv_0/base_link", stamp, -np.pi, 2 * np.pi / 720, np.asarray(ranges, np.float32), 0.05, 30.0)


@pytest.mark.parametrize("model", ["cls", "dyn-lstm", "dyn-map"])
def test_online_equals_training_path(model, samples):
    torch.manual_seed(0)
    net = nets.build(model, "fast").eval()
    spec = net.spec
    feat = Featurizer(_info(samples[0]), THESIS, "ekf")
    xs = []
    for s in samples:
        feat.push(s)
        x = feat.inputs(spec.inputs)
        xs.append(np.stack([x[k].astype(np.float32) for k in spec.inputs]))
    with torch.no_grad():
        seq = net.probabilities(net(torch.from_numpy(np.stack(xs))[None])[0])[0].numpy()
    det = OnlineDetector(net, THESIS, "ekf", occupancy=samples[0]["occupancy"])
    for t, s in enumerate(samples):
        p = det.heatmap(_scan(s["fused"]), s["pose_est"])
        # dynamic detectors answer on the current scan's pixels only
        want = seq[t, 0] * feat_scan_pixels(s) if spec.task == "dyn" else seq[t]
        np.testing.assert_allclose(p, want, atol=1e-5)


def feat_scan_pixels(s):
    from fleetsim.detector.grids.robot_grid import scan_grid
    from fleetsim.detector.inputs import FUSED_ANGLES
    return scan_grid(s["fused"], FUSED_ANGLES, THESIS)


def test_output_unchanged_when_hit_ids_are_shuffled():
    torch.manual_seed(3)
    net = nets.build("cls", "fast")
    runs = []
    for shuffle in (False, True):
        world = make_world(RecordSpec(Episode("machine_room", preset="thesis"), seed=4, minutes=0.1))
        rng = np.random.default_rng(0)
        det = OnlineDetector(net, THESIS)
        out = []
        for k in range(8):
            obs = world.observations[world.robots[0].name] if k == 0 else world.step()[world.robots[0].name]
            if shuffle:          # scramble every truth array the world handed out
                for truth in (obs.fused_truth, *obs.truths):
                    rng.shuffle(truth.object)
                    rng.shuffle(truth.kind)
            out.append(det.heatmap(obs.fused, obs.estimate.pose))
        runs.append(np.stack(out))
    np.testing.assert_array_equal(runs[0], runs[1])


def test_preprocessing_masks_the_classifier_input(samples):
    torch.manual_seed(1)
    cls_net = nets.build("cls", "fast").eval()
    occ = samples[0]["occupancy"]
    pre = OnlineDetector(nets.build("dif"), THESIS, occupancy=occ)
    det = OnlineDetector(cls_net, THESIS, occupancy=occ, preprocess=pre)
    ref_pre = OnlineDetector(nets.build("dif"), THESIS, occupancy=occ)
    plain = OnlineDetector(cls_net, THESIS, occupancy=occ)
    from scipy import ndimage
    yy, xx = np.mgrid[-6:7, -6:7]
    disc = xx ** 2 + yy ** 2 <= 36                     # the 0.3 m label disc at 0.05 m
    kept = 0
    for s in samples[:4]:
        scan = _scan(s["fused"])
        got = det.heatmap(scan, s["pose_est"])
        keep = ndimage.binary_dilation(ref_pre.heatmap(scan, s["pose_est"]) > 0.5, disc)
        plain._push(scan, s["pose_est"], None)
        want = plain._forward(plain._input() * keep)
        np.testing.assert_allclose(got, want, atol=1e-5)
        kept += keep.sum()
    assert kept > 0
    with pytest.raises(ValueError, match="grid dynamic detector"):
        OnlineDetector(cls_net, THESIS, preprocess=OnlineDetector(nets.build("cls", "fast"), THESIS))


def test_the_gate_keeps_the_dynamic_detectors_operating_point():
    """The gate thresholds p_dyn where the dynamic detector itself would (its operating
    point): the shipped DYN-MAP never reaches 0.5, so a fixed 0.5 gate zeroed every input.
    Training builds the same gate."""
    from fleetsim.data.training import preprocess_gate
    cls_net = nets.build("cls", "fast")
    pre = OnlineDetector(nets.build("dif"), THESIS)
    pre.threshold = 0.2
    assert OnlineDetector(cls_net, THESIS, preprocess=pre).gate.threshold == 0.2
    assert OnlineDetector(cls_net, THESIS, preprocess=pre, preprocess_threshold=0.6).gate.threshold == 0.6
    shipped = OnlineDetector.load("shipped", "dyn-map", "ekf")
    assert shipped.threshold < 0.5
    assert preprocess_gate("dyn-map", "ekf").threshold == shipped.threshold


def test_bad_inputs():
    det = OnlineDetector(nets.build("cls", "fast"), THESIS)
    bad = Scan("cob_0/laser_front", 0.0, -2.35, 0.0087, np.ones(541, np.float32), 0.05, 30.0)
    with pytest.raises(ValueError, match="laser_front.*541 beams.*720"):
        det.step(bad)
    with pytest.raises(ValueError, match="pose must be a finite"):
        det.step(_scan(np.ones(720)), pose=[0.0, np.nan, 0.0])
    with pytest.raises(ValueError, match="use heatmap"):
        OnlineDetector(nets.build("dyn-map", "fast"), THESIS).step(_scan(np.ones(720)))
    with pytest.raises(weights.WeightsError, match="does not exist"):
        OnlineDetector.load("/nonexistent/cls.pt")


def test_eval_refuses_training_pairs_and_unknown_models(tmp_path):
    meta = {"trained_on": [("machine_room", 5), ("gen_lab_1", 9)]}
    check_unseen(meta, "machine_room", [4, 6])
    with pytest.raises(ValueError, match=r"trained on world 'machine_room' with seed\(s\) \[5\]"):
        check_unseen(meta, "machine_room", [4, 5])
    path = tmp_path / "cls.pt"
    weights.save(path, nets.build("cls", "fast"), "fast", THESIS, "ekf", meta)
    with pytest.raises(ValueError, match="trained on world 'machine_room'"):
        evaluate(EvalSpec("cls", str(path), Episode("machine_room", preset="thesis"), seeds=(5,), minutes=0.01), progress=False)
    with pytest.raises(ValueError, match="unknown model 'yolo'"):
        EvalSpec("yolo")
    with pytest.raises(ValueError, match="free-space check filters a classifier's hypotheses, not dyn-map"):
        EvalSpec("dyn-map", free_space=True)
    with pytest.raises(ValueError, match="classes: the class rule of a classifier's extraction, not dyn-map's"):
        EvalSpec("dyn-map", classes="nms")


def test_eval_dif_writes_the_keys():
    out = evaluate(EvalSpec("dif", episode=Episode("machine_room", preset="thesis"), seeds=(2,), minutes=0.05), progress=False)
    assert out["frames"] == 30 and set(out) >= {"precision", "recall", "pos_error_m", "match_radius_m"}
    assert 0 <= out["precision"] <= 1 and out["recall"] > 0.9       # DIF finds nearly every dynamic pixel


def test_operating_point_sweep_and_loading(tmp_path):
    from fleetsim.data.evaluate import _best
    hist = np.zeros((2, 1000), np.int64)
    hist[0, 800] = 90          # positives at p = 0.80
    hist[0, 100] = 10          # and some at 0.10
    hist[1, 300] = 50          # negatives at p = 0.30
    best = _best(None, hist)
    assert best["threshold"] == 0.3 and best["precision"] == 1.0 and best["recall"] == 0.9
    path = tmp_path / "dyn-map-ekf.pt"
    weights.save(path, nets.build("dyn-map", "fast"), "fast", THESIS, "ekf", {"trained_on": []})
    (tmp_path / "dyn-map-ekf.operating.json").write_text('{"threshold": 0.25}')
    assert OnlineDetector.load(path, model="dyn-map").threshold == 0.25
    cpath = tmp_path / "cls-ekf.pt"
    weights.save(cpath, nets.build("cls", "fast"), "fast", THESIS, "ekf", {"trained_on": []})
    (tmp_path / "cls-ekf.operating.json").write_text('{"threshold": 0.35}')
    assert OnlineDetector.load(cpath, model="cls").extract.threshold == 0.35
    assert OnlineDetector.load(cpath, model="cls").extract.classes == "independent"
    (tmp_path / "cls-ekf.operating.json").write_text('{"threshold": 0.35, "classes": "argmax"}')
    assert OnlineDetector.load(cpath, model="cls").extract.classes == "argmax"
    # fleetsim eval --classes replaces the rule and keeps the operating point's threshold.
    from fleetsim.data.evaluate import build_detector
    det, _ = build_detector(EvalSpec("cls", str(cpath), classes="nms"), None, 30.0)
    assert (det.extract.classes, det.extract.threshold) == ("nms", 0.35)


def test_a_gated_classifier_runs_behind_the_gate_it_was_trained_behind(tmp_path):
    cls_path = tmp_path / "cls-pre.pt"
    weights.save(cls_path, nets.build("cls", "fast"), "fast", THESIS, "ekf", {"trained_on": [], "preprocess": "dyn-map"})
    other = tmp_path / "dyn-map-other.pt"
    for path, marker in ((gate_path(cls_path), "its gate"), (other, "another")):
        weights.save(path, nets.build("dyn-map", "fast"), "fast", THESIS, "ekf", {"trained_on": [], "marker": marker})
    occupancy = OccupancyGrid(np.zeros((10, 10), np.int8), 0.05, (0.0, 0.0))
    marker = lambda det: det.preprocess.weights_blob["metadata"]["marker"]  # noqa: E731
    assert gate_path(cls_path).name == "cls-pre.gate.pt"
    assert marker(OnlineDetector.load(cls_path, "cls", "ekf", occupancy=occupancy)) == "its gate"
    assert marker(OnlineDetector.load(cls_path, "cls", "ekf", occupancy=occupancy, preprocess="dyn-map")) == "its gate"
    named = OnlineDetector.load(cls_path, "cls", "ekf", occupancy=occupancy, preprocess=f"dyn-map:{other}")
    assert marker(named) == "another"
    assert OnlineDetector.load(cls_path, "cls", "ekf", occupancy=occupancy, preprocess=None).preprocess is None


def test_training_behind_a_gate_pins_a_copy_of_it_beside_the_weights(tmp_path):
    from fleetsim.data.training import pin_gate
    from fleetsim.detector.grids.online import operating_path
    src = tmp_path / "dm.pt"
    weights.save(src, nets.build("dyn-map", "fast"), "fast", THESIS, "ekf", {"trained_on": []})
    operating_path(src).write_text('{"threshold": 0.35}')
    cls_path = tmp_path / "out" / "model.pt"
    cls_path.parent.mkdir()
    pin_gate(f"dyn-map:{src}", "ekf", cls_path)
    assert gate_path(cls_path).read_bytes() == src.read_bytes()
    assert operating_path(gate_path(cls_path)).read_text() == '{"threshold": 0.35}'
    pin_gate("dif", "ekf", tmp_path / "dif-gated.pt")               # DIF has no weights to copy
    assert not gate_path(tmp_path / "dif-gated.pt").exists()


def test_a_detector_frame_runs_on_one_torch_and_one_blas_thread():
    """OpenBLAS' default (a thread per core) slowed CLS-POINTS alone and more under load;
    the frame block sets both pools and restores them, and nested blocks set nothing again."""
    import torch
    from threadpoolctl import threadpool_info

    from fleetsim.detector.threads import torch_threads

    def blas():
        return [p["num_threads"] for p in threadpool_info() if p["user_api"] == "blas"]

    before_torch, before_blas = torch.get_num_threads(), blas()
    with torch_threads(1):
        assert torch.get_num_threads() == 1 and set(blas()) <= {1}
        with torch_threads(1):
            assert set(blas()) <= {1}
    assert torch.get_num_threads() == before_torch and blas() == before_blas
