"""fleetsim.detector.tracking: one class per robot, decided over frames in the pose's frame."""
import dataclasses

import numpy as np
import pytest

from fleetsim.detector.tracking import ClassTracker, TrackedDetector, TrackerConfig
from fleetsim.core.messages import RelativeDetection
from fleetsim.core.detector import Detector, DetectorInfo

HOME = (0.0, 0.0, 0.0)


def hyp(cls, x, y, confidence=1.0):
    return RelativeDetection(cls, np.array([x, y], float), 0.01 * np.eye(2), confidence)


def tie(x, y):
    """geom's view of a 0.6 m face: one half-confident hypothesis of each class, the
    Care-O-bot's centre a little nearer than the Rob@Work's."""
    return [hyp("cob", x, y, 0.5), hyp("raw", x + 0.08, y, 0.5)]


def test_a_robot_seen_as_a_tie_keeps_the_class_an_earlier_view_showed():
    t = ClassTracker()
    assert [h.cls for h in t.step(tie(3.0, 0.0), HOME)] == ["cob"]       # no evidence yet: the first class
    t.reset()
    assert [h.cls for h in t.step([hyp("raw", 3.1, 0.0, 0.9)], HOME)] == ["raw"]
    for _ in range(5):
        out = t.step(tie(3.0, 0.05), HOME)
        assert len(out) == 1 and out[0].cls == "raw"
        assert out[0].xy == pytest.approx([3.08, 0.05])       # the Rob@Work's own estimate of the centre
        assert out[0].confidence == 0.5


def test_the_tracks_live_in_the_frame_of_the_pose_not_the_observers():
    t = ClassTracker()
    t.step([hyp("raw", 3.0, 0.0)], HOME)                      # the robot at (3, 0) on the map
    # The observer drove to (3, -3) and turned left: the same robot is now 3 m straight ahead.
    out = t.step(tie(3.0, 0.0), (3.0, -3.0, np.pi / 2))
    assert [h.cls for h in out] == ["raw"]
    # Read as if the observer had not moved, (3, 0) relative would be (3, 0) on the map
    # again -- so put the robot elsewhere to show the pose is used.
    t2 = ClassTracker()
    t2.step([hyp("raw", 3.0, 0.0)], HOME)
    assert [h.cls for h in t2.step(tie(0.0, 3.0), (0.0, 0.0, -np.pi / 2))] == ["raw"]
    assert [h.cls for h in ClassTracker().step(tie(0.0, 3.0), (0.0, 0.0, -np.pi / 2))] == ["cob"]


def test_old_evidence_fades_so_consistent_new_views_win():
    cfg = TrackerConfig(forget=0.5)
    t = ClassTracker(cfg)
    for _ in range(3):
        t.step([hyp("cob", 2.0, 1.0)], HOME)
    classes = [t.step([hyp("raw", 2.0, 1.0, 0.8)], HOME)[0].cls for _ in range(4)]
    assert classes[0] == "cob" and classes[-1] == "raw"
    t = ClassTracker(TrackerConfig(forget=1.0))               # no forgetting: 3 x 1.0 outweighs 3 x 0.8
    for _ in range(3):
        t.step([hyp("cob", 2.0, 1.0)], HOME)
    assert [t.step([hyp("raw", 2.0, 1.0, 0.8)], HOME)[0].cls for _ in range(3)] == ["cob"] * 3


def test_two_robots_keep_two_tracks_and_an_unseen_one_is_forgotten():
    t = ClassTracker(TrackerConfig(max_missed=2))
    out = t.step([hyp("raw", 2.0, 0.0), hyp("cob", -2.0, 0.0, 0.9)], HOME)
    assert [h.cls for h in out] == ["raw", "cob"] and len(t.tracks) == 2
    out = t.step(tie(2.0, 0.0) + tie(-2.0, 0.1), HOME)
    assert sorted((round(h.xy[0]), h.cls) for h in out) == [(-2, "cob"), (2, "raw")]
    for _ in range(3):
        t.step(tie(-2.0, 0.0), HOME)                          # the Rob@Work out of view
    assert len(t.tracks) == 1
    assert [h.cls for h in t.step(tie(2.0, 0.0) + tie(-2.0, 0.0), HOME)] == ["cob", "cob"]


def test_close_robots_keep_their_tracks_where_the_nearest_track_would_swap_them():
    t = ClassTracker(TrackerConfig(gate_m=0.6, group_m=0.3))
    t.step([hyp("raw", 0.0, 0.0), hyp("cob", 0.5, 0.0)], HOME)
    # Both moved +0.4 m: the Rob@Work's group is now nearest the Care-O-bot's track
    # (0.1 m) -- greedy nearest-track matching would take it, leaving the Care-O-bot
    # (0.9 m from the Rob@Work's track) to start a track of no evidence. One-to-one, both
    # keep theirs.
    out = t.step([hyp("cob", 0.4, 0.0, 0.5), hyp("raw", 0.45, 0.0, 0.5),
                  hyp("cob", 0.9, 0.0, 0.4), hyp("raw", 0.95, 0.0, 0.4)], HOME)
    assert [(round(h.xy[0], 2), h.cls) for h in out] == [(0.45, "raw"), (0.9, "cob")]
    assert len(t.tracks) == 2


def test_the_gate_and_max_missed_bound_a_track():
    t = ClassTracker(TrackerConfig(gate_m=0.6, max_missed=2))
    t.step([hyp("raw", 1.0, 0.0)], HOME)
    assert t.step(tie(1.5, 0.0), HOME)[0].cls == "raw"              # 0.5 m on: the same track
    assert t.step(tie(2.2, 0.0), HOME)[0].cls == "cob" and len(t.tracks) == 2   # 0.7 m: a new one
    t = ClassTracker(TrackerConfig(max_missed=2))
    t.step([hyp("raw", 1.0, 0.0)], HOME)
    t.step([], HOME)
    t.step([], HOME)
    assert len(t.tracks) == 1                                        # missed twice: kept
    assert t.step(tie(1.0, 0.0), HOME)[0].cls == "raw"
    for _ in range(3):
        t.step([], HOME)
    assert not t.tracks                                              # missed three times: gone


def test_the_gate_of_an_unseen_track_widens_by_gate_growth_m_per_frame():
    """A robot found again 3 frames after its last view may be up to gate_m + 2 x
    gate_growth_m from its track; farther, it starts a new track, and so it does with no growth."""
    def after_gap(growth, x):
        t = ClassTracker(TrackerConfig(gate_m=0.6, gate_growth_m=growth, max_missed=10))
        t.step([hyp("raw", 1.0, 0.0)], HOME)
        t.step([], HOME)
        t.step([], HOME)
        return t.step(tie(x, 0.0), HOME)[0].cls, len(t.tracks)
    assert after_gap(0.1, 1.0 + 0.79) == ("raw", 1)           # within 0.6 + 2 x 0.1
    assert after_gap(0.1, 1.0 + 0.81) == ("cob", 2)           # beyond it: a new track
    assert after_gap(0.0, 1.0 + 0.61) == ("cob", 2)           # no growth: the plain gate
    t = ClassTracker(TrackerConfig(gate_m=0.6, gate_growth_m=1.0))
    t.step([hyp("raw", 1.0, 0.0)], HOME)
    assert t.step(tie(1.7, 0.0), HOME)[0].cls == "cob"        # a track seen last frame: no growth


def test_a_tracked_detector_takes_the_detectors_tracker_settings():
    class Own(_Twice):
        tracker_config = TrackerConfig(gate_growth_m=0.1, max_missed=100)
    assert TrackedDetector(Own()).tracker.config == Own.tracker_config
    assert TrackedDetector(Own(), TrackerConfig()).tracker.config == TrackerConfig()   # given: it wins
    assert TrackedDetector(_Twice()).tracker.config == TrackerConfig()


def test_one_frame_gives_one_hypothesis_per_robot():
    out = ClassTracker().step([hyp("cob", 1.0, 1.0, 0.6), hyp("raw", 1.2, 1.1, 0.7), hyp("raw", 4.0, 0.0, 0.4)],
                              HOME)
    assert [(h.cls, h.confidence) for h in out] == [("raw", 0.7), ("raw", 0.4)]


def test_bad_inputs_are_named():
    t = ClassTracker()
    with pytest.raises(ValueError, match="pose must be 3 finite numbers"):
        t.step([], (0.0, np.nan, 0.0))
    with pytest.raises(ValueError, match="pose must be 3 finite numbers"):
        t.step([], (0.0, 0.0))
    with pytest.raises(ValueError, match="class 'agv' is not one of"):
        t.step([hyp("agv", 1.0, 0.0)], HOME)
    with pytest.raises(ValueError, match="hypothesis 1: non-finite position"):
        t.step([hyp("cob", 1.0, 0.0), hyp("raw", np.nan, 0.0)], HOME)
    with pytest.raises(ValueError, match=r"hypothesis 0: xy must have shape \(2,\)"):
        t.step([RelativeDetection("cob", np.zeros(3), np.eye(2))], HOME)
    with pytest.raises(ValueError, match="hypothesis 0: confidence must be in"):
        t.step([hyp("cob", 1.0, 0.0, np.nan)], HOME)
    assert not t.tracks                                              # nothing half-done
    with pytest.raises(ValueError, match="classes must be distinct"):
        ClassTracker(classes=("cob", "cob"))
    with pytest.raises(ValueError, match="not the string 'cob'"):
        ClassTracker(classes="cob")
    with pytest.raises(ValueError, match="config must be a TrackerConfig"):
        ClassTracker(None)
    for bad in (dict(group_m=0.0), dict(gate_m=np.inf), dict(forget=0.0), dict(forget=1.5),
                dict(group_m="1"), dict(max_missed=-1), dict(max_missed=2.5), dict(gate_growth_m=-0.1),
                dict(gate_growth_m=np.nan)):
        with pytest.raises(ValueError, match=f"TrackerConfig.{next(iter(bad))}"):
            TrackerConfig(**bad)


class _Twice(Detector):
    """A stand-in detector: both classes at one place every frame."""
    grid = "the grid"
    info = DetectorInfo(("cob", "raw"))

    def __init__(self):
        self.resets = 0

    def step(self, scan, pose=None, stamp=None):
        return tie(*scan)

    def reset(self):
        self.resets += 1


def test_a_tracked_detector_needs_the_pose_and_resets_both():
    det = TrackedDetector(_Twice())
    assert det.grid == "the grid" and det.info is _Twice.info     # the detector's members show through
    with pytest.raises(ValueError, match="needs the observer's pose"):
        det.step((2.0, 0.0))
    det.tracker.step([hyp("raw", 2.0, 0.0)], HOME)
    assert [h.cls for h in det.step((2.0, 0.0), HOME)] == ["raw"]
    det.reset()
    assert det.detector.resets == 1 and not det.tracker.tracks
    assert [h.cls for h in det.step((2.0, 0.0), HOME)] == ["cob"]


def test_eval_tracks_only_hypotheses_and_not_while_choosing_the_threshold():
    from fleetsim.data.evaluate import EvalSpec, evaluate
    from fleetsim.sim.episode import Episode
    with pytest.raises(ValueError, match="track: class tracking follows robot hypotheses, which dyn-lstm"):
        EvalSpec("dyn-lstm", track=True)
    with pytest.raises(ValueError, match="choose the operating point without class tracking"):
        evaluate(EvalSpec("cls", track=True), progress=False, sweep=True)
    spec = EvalSpec("geom", episode=Episode("lab", preset="thesis"), localization="grt", seeds=(3100,), minutes=0.1)
    plain = evaluate(spec, progress=False)
    tracked = evaluate(dataclasses.replace(spec, track=True), progress=False)
    assert plain["track"] is False and tracked["track"] is True and tracked["frames"] == 60
    # One hypothesis per robot: never more hypotheses than the plain geom gives.
    n = {k: r["details"]["per_class"] for k, r in (("plain", plain), ("tracked", tracked))}
    fp = {k: sum(c["fp"] for c in v.values()) for k, v in n.items()}
    assert fp["tracked"] < fp["plain"]


def test_eval_refuses_calibrating_tracked_hypotheses(tmp_path):
    from fleetsim.cli import main
    assert main(["eval", "--model", "geom", "--track", "--calibrate", str(tmp_path / "c.json")]) == 2


def test_a_detector_that_weighs_its_views_gives_the_tracker_its_evidence():
    """With ``evidence``, a hypothesis gives every class its share (the Rob@Work label
    of three weak views loses to the Care-O-bot they mostly support); None falls back to
    the hypothesis' confidence on its class."""
    shares = {3.0: np.array([0.7, 0.3]), 3.05: None}
    t = ClassTracker(classes=("cob", "raw"), evidence=lambda h: shares[round(float(h.xy[0]), 2)])
    for _ in range(3):
        out = t.step([hyp("raw", 3.0, 0.0, 0.5)], HOME)
    assert [h.cls for h in out] == ["cob"] and out[0].confidence == 0.5
    t.reset()
    assert [h.cls for h in t.step([hyp("raw", 3.05, 0.0, 0.5)], HOME)] == ["raw"]


def test_a_tracked_detector_takes_the_evidence_of_the_detector_it_wraps_now():
    """The evidence is read from ``.detector`` at every frame: a detector swapped in after
    construction gives its own, and one without ``class_evidence`` gives none."""
    det = TrackedDetector(_Twice(), classes=("cob", "raw"))
    det.detector.class_evidence = lambda h: np.array([0.0, 1.0])      # the tie's Rob@Work, always
    assert [h.cls for h in det.step((2.0, 0.0), HOME)] == ["raw"]
    det.reset()
    det.detector = _Twice()                                          # no evidence of its own
    assert [h.cls for h in det.step((2.0, 0.0), HOME)] == ["cob"]


def test_evidence_of_the_wrong_length_is_named():
    t = ClassTracker(classes=("cob", "raw"), evidence=lambda h: np.array([1.0, 0.0, 0.0]))
    with pytest.raises(ValueError, match="evidence must give 2 finite numbers"):
        t.step([hyp("raw", 3.0, 0.0)], HOME)
