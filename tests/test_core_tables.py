"""Every shared table has one home in ``fleetsim.core``: the robot catalogue, the fused-scan
layout, the recording schema and the thesis' figures are read from there, and their users
agree with it."""
import json
import re
from pathlib import Path

import numpy as np
import pytest

from fleetsim.core import recording as schema
from fleetsim.core.robots import DETECTOR_CLASSES, ROBOTS, circle, d_shape, rectangle
from fleetsim.core.scan import FUSED_ANGLE_MIN, FUSED_ANGLES, FUSED_BINS, FUSED_INCREMENT
from fleetsim.core.thesis import THESIS_FIGURES, thesis_figures

ROOT = Path(__file__).resolve().parent.parent
SOURCES = ("fleetsim", "detector", "localization", "worlds", "benchmarks")


def test_the_catalogue_holds_the_robots_footprints():
    assert ROBOTS["cob"].footprint.polygon == d_shape(0.30, 0.22)
    assert ROBOTS["raw"].footprint.polygon == rectangle(1.0, 0.6)
    assert ROBOTS["agv"].footprint.radius == 0.25 and ROBOTS["agv"].footprint.outline() == circle(0.25)
    # the D as the simulator has always had it: micrometre vertices, counter-clockwise
    v = ROBOTS["cob"].footprint.vertices()
    assert v.shape == (15, 2) and np.all(np.round(v, 6) == v)
    assert (v[1, 0], v[1, 1], v[-1, 0]) == (0.077646, -0.289778, -0.22)


def test_the_simulator_reads_its_robot_shapes_from_the_catalogue():
    from fleetsim.sim.movers import ROBOT_TYPES
    assert list(ROBOT_TYPES) == list(ROBOTS)
    for name, t in ROBOT_TYPES.items():
        assert t.footprint is ROBOTS[name].footprint and t.height_m == ROBOTS[name].height_m


def test_the_detector_footprints_and_classes_are_the_catalogues():
    from fleetsim.detector import footprints, labels
    assert list(footprints.SHAPES) == list(ROBOTS)
    for name, shape in footprints.SHAPES.items():
        np.testing.assert_array_equal(shape.vertices, np.array(ROBOTS[name].footprint.outline()))
    assert labels.CLASSES == DETECTOR_CLASSES == ("cob", "raw")      # the shipped weights' channel order


def test_the_detector_reads_the_fused_layout_from_core():
    from fleetsim.detector import inputs
    from fleetsim.detector.points import features as points
    assert FUSED_ANGLES.shape == (FUSED_BINS,) and not FUSED_ANGLES.flags.writeable
    np.testing.assert_array_equal(FUSED_ANGLES, FUSED_ANGLE_MIN + np.arange(FUSED_BINS) * FUSED_INCREMENT)
    assert inputs.FUSED_ANGLES is FUSED_ANGLES and points.BEAM_STEP == FUSED_INCREMENT


def _fake_recording(path: Path, fmt: str = schema.FORMAT) -> Path:
    path.mkdir()
    n = 2
    arrays = {k: np.zeros((n, 3)) for k in schema.SAMPLE_KEYS}
    np.savez_compressed(path / "shard_00000.npz", **arrays)
    import hashlib
    digest = hashlib.sha256((path / "shard_00000.npz").read_bytes()).hexdigest()
    (path / "manifest.json").write_text(json.dumps(
        {"format": fmt, "samples": n, "shards": [{"file": "shard_00000.npz", "samples": n, "sha256": digest}]}))
    return path


def test_the_recording_users_share_one_tag_and_key_list(tmp_path):
    from fleetsim.data import record
    from fleetsim.detector.recording import Recording, RecordingError
    from fleetsim.ros import runlog
    assert record.FORMAT is runlog.RECORDING_FORMAT is schema.FORMAT
    assert tuple(record.VARIANTS) == schema.VARIANT_NAMES
    rec = Recording(_fake_recording(tmp_path / "ok"))
    assert set(rec.shard(0)) == set(schema.SAMPLE_KEYS)
    with pytest.raises(RecordingError, match="format 'fleetsim-recording/0'"):
        Recording(_fake_recording(tmp_path / "old", "fleetsim-recording/0"))


def test_a_recorded_sample_holds_the_schemas_keys(tmp_path):
    from fleetsim.data.record import RecordSpec, record
    from fleetsim.detector.recording import Recording
    from fleetsim.sim.episode import Episode
    m = record(RecordSpec(Episode("machine_room", preset="thesis"), minutes=0.01, shard_size=10),
               tmp_path / "rec", progress=False)
    assert m["format"] == schema.FORMAT
    assert set(Recording(tmp_path / "rec").shard(0)) == set(schema.SAMPLE_KEYS + schema.FUSED_KEYS)


def test_every_study_row_quotes_the_thesis_from_core():
    from fleetsim.benchmarks.studies import detection, generalization, localization_uncertainty as lu
    figures = {f.values for f in THESIS_FIGURES.values()} | {(f.precision_pct, f.recall_pct, None)
                                                              for f in THESIS_FIGURES.values()}
    quoted = [r for r in detection.ROWS if r.thesis != (None, None, None)]
    assert quoted and all(r.thesis in figures for r in quoted)
    assert detection.ROWS[0].thesis == thesis_figures("cls", "WH", "ekf")
    cfg = lu.LocalizationUncertaintyConfig((1,), 1.0, lu.MODELS, tuple(lu.ROOMS), "thesis")
    assert len(lu.rows(cfg)) == 26 and all(r.thesis in figures for r in lu.rows(cfg))
    g = generalization.rows(generalization.GeneralizationConfig("grt", (1,), 1.0, ("dyn-map",), ("MR+STC-ROB",)))
    assert g[0].thesis == (THESIS_FIGURES[("dyn-map", "MR+STC-ROB", "grt")].precision_pct,
                           THESIS_FIGURES[("dyn-map", "MR+STC-ROB", "grt")].recall_pct, None)


def test_the_results_page_quotes_the_thesis_from_core():
    from fleetsim.benchmarks.runner.results_page import HEADLINES
    p, r, _ = thesis_figures("cls", "WH", "ekf")
    assert any(h.thesis.startswith(f"{p:.2f}% / {r:.2f}%") for h in HEADLINES)
    with pytest.raises(KeyError, match="no figures"):
        thesis_figures("cls", "nowhere", "ekf")


@pytest.mark.parametrize("literal", ["fleetsim-recording/", "91.07", "86.68"])
def test_a_shared_literal_is_written_only_in_core(literal):
    where = sorted(str(p.relative_to(ROOT)) for top in SOURCES for p in (ROOT / top).rglob("*.py")
                   if re.search(re.escape(literal), p.read_text()))
    assert where and all(w.startswith("fleetsim/core/") for w in where), where
