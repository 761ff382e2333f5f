"""fleetsim record -> fleetsim.detector.recording: protocol, determinism, integrity errors."""
import json

import numpy as np
import pytest

from fleetsim.detector.recording import Recording, RecordingError
from fleetsim.data.record import RecordSpec, record
from fleetsim.sim.episode import Episode
from fleetsim.core.scan import HitKind

SHORT = dict(minutes=0.05, shard_size=20)          # 31 samples at 10 Hz, two shards


@pytest.fixture(scope="module")
def mr_dyn(tmp_path_factory):
    out = tmp_path_factory.mktemp("rec") / "mr_dyn"
    record(RecordSpec.of_variant("MR+DYN-OBJ", seed=4, **SHORT), out, progress=False)
    return out


def test_protocol_and_manifest(mr_dyn):
    rec = Recording(mr_dyn)
    m = rec.manifest
    assert len(rec) == 31 and [s["samples"] for s in m["shards"]] == [20, 11]
    assert m["robots"] == ["agv_0", "cob_1", "raw_2"] and m["ego"] == "agv_0"
    assert m["scan_hz"] == 10.0 and m["seed"] == 4 and m["spec"]["variant"] == "MR+DYN-OBJ"
    assert m["world"]["name"] == "machine_room" and len(m["world"]["sha256"]) == 64
    a = rec.arrays()
    assert a["scans"].shape == (31, 2, 541) and a["fused"].shape == (31, 720)
    np.testing.assert_allclose(np.diff(a["t"]), 0.1)
    kinds = {o["name"]: o["kind"] for o in rec.objects}
    assert sum(k == HitKind.OBSTACLE for k in kinds.values()) == 3
    assert a["mover_poses"].shape[1] == len(m["movers"])
    # The ego moved (random goals) and its EKF estimate stays near the truth.
    assert np.hypot(*(a["pose_true"][-1, :2] - a["pose_true"][0, :2])) > 0.3
    assert np.max(np.hypot(*(a["pose_est"][:, :2] - a["pose_true"][:, :2]).T)) < 0.3


def test_same_seed_same_recording(tmp_path, mr_dyn):
    record(RecordSpec.of_variant("MR+DYN-OBJ", seed=4, **SHORT), tmp_path / "again", progress=False)
    first = json.loads((mr_dyn / "manifest.json").read_text())["shards"]
    again = json.loads((tmp_path / "again" / "manifest.json").read_text())["shards"]
    assert [s["sha256"] for s in first] == [s["sha256"] for s in again]


def test_static_270_scanner_stands_still(tmp_path):
    record(RecordSpec(Episode("lab", preset="thesis"), scanner="static-270", **SHORT), tmp_path / "s", progress=False)
    rec = Recording(tmp_path / "s")
    a = rec.arrays()
    assert a["scans"].shape[1:] == (1, 541) and "fused" not in a
    assert np.max(np.abs(a["pose_true"] - a["pose_true"][0])) < 1e-9
    assert rec.manifest["scanners"][0]["frame_id"] == "agv_0/laser_front"


def test_variants_add_their_objects(tmp_path):
    record(RecordSpec.of_variant("MR+STC-OBJ", **SHORT), tmp_path / "o", progress=False)
    record(RecordSpec.of_variant("MR+STC-ROB", **SHORT), tmp_path / "r", progress=False)
    objs = Recording(tmp_path / "o").objects
    assert sum(o["kind"] == HitKind.UNMAPPED for o in objs) == 4
    objs = Recording(tmp_path / "r").objects
    assert sum(o["name"].startswith("parked_") for o in objs) == 2
    with pytest.raises(ValueError, match="unknown variant"):
        RecordSpec.of_variant("MARS")


def _copy(src, dst):
    import shutil
    shutil.copytree(src, dst)
    return dst


def test_integrity_errors(tmp_path, mr_dyn):
    d = _copy(mr_dyn, tmp_path / "corrupt")
    shard = d / "shard_00001.npz"
    shard.write_bytes(shard.read_bytes()[:-100])
    with pytest.raises(RecordingError, match="shard_00001.npz.*corrupt or truncated"):
        Recording(d)
    with pytest.raises(RecordingError, match="cannot read shard"):
        Recording(d, verify=False).arrays()
    d = _copy(mr_dyn, tmp_path / "missing")
    (d / "shard_00000.npz").unlink()
    with pytest.raises(RecordingError, match="missing"):
        Recording(d)
    d = _copy(mr_dyn, tmp_path / "count")
    m = json.loads((d / "manifest.json").read_text())
    m["samples"] += 1
    (d / "manifest.json").write_text(json.dumps(m))
    with pytest.raises(RecordingError, match="manifest says"):
        Recording(d)
    with pytest.raises(RecordingError, match="no manifest"):
        Recording(tmp_path)
    with pytest.raises(FileExistsError, match="not empty"):
        record(RecordSpec(**SHORT), mr_dyn, progress=False)


def test_realism_profile_recording_at_the_thesis_rate(tmp_path):
    record(RecordSpec(Episode("lab", preset="thesis-realistic"), **SHORT), tmp_path / "rea", progress=False)
    m = Recording(tmp_path / "rea").manifest
    assert m["scan_hz"] == 10.0 and m["sim_config"]["realism"] is True
