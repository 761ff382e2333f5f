"""Stateful-training datasets: windows, resets, and independence from the worker count."""
import numpy as np
import pytest
import torch

from fleetsim.detector.grids.datasets import SequenceDataset, recording_source, stream_batches
from fleetsim.data import stream as data_stream
from fleetsim.data.record import RecordSpec, record
from fleetsim.sim.episode import Episode


def _gen_source(b):
    return data_stream.stream(seed=7, stream_index=b, steps_per_room=6, localization="grt")


def test_generated_streams_do_not_depend_on_worker_count():
    def batches(workers):
        ds = SequenceDataset(_gen_source, streams=2, window=4, inputs=("binary", "accumulated"),
                             targets=("semi_pixels", "classes"), windows_per_stream=3)
        return list(stream_batches(ds, num_workers=workers))
    serial, parallel = batches(0), batches(2)
    assert len(serial) == len(parallel) == 3
    for a, b in zip(serial, parallel):
        assert a["inputs"].shape == (2, 4, 2, 224, 224) and a["classes"].shape == (2, 4, 3, 224, 224)
        for k in a:
            assert torch.equal(a[k], b[k]), k
    # Rooms of 6 steps: window 2 starts a new room at its third step (6 = 4 + 2).
    np.testing.assert_array_equal(serial[0]["reset"][0].numpy(), [True, False, False, False])
    np.testing.assert_array_equal(serial[1]["reset"][0].numpy(), [False, False, True, False])


def test_streams_are_keyed_by_seed_and_index():
    a = next(data_stream.stream(seed=1, stream_index=0, steps_per_room=3))
    b = next(data_stream.stream(seed=1, stream_index=0, steps_per_room=3))
    c = next(data_stream.stream(seed=1, stream_index=1, steps_per_room=3))
    np.testing.assert_array_equal(a["fused"], b["fused"])
    assert a["world"] == b["world"] and (a["world"] != c["world"] or not np.array_equal(a["fused"], c["fused"]))
    assert "warehouse" not in a["world"]


def test_recording_source_and_stream_end(tmp_path):
    record(RecordSpec(Episode("lab", preset="thesis"), minutes=0.02), tmp_path / "r", progress=False)   # 13 samples
    ds = SequenceDataset(recording_source([tmp_path / "r"]), streams=1, window=5, inputs=("static_crop",),
                         targets=("fully_pixels",))
    batches = list(stream_batches(ds))
    assert len(batches) == 2                                   # 13 samples -> two whole windows
    assert batches[0]["reset"][0, 0] and not batches[1]["reset"][0].any()
    assert batches[0]["inputs"].shape == (1, 5, 1, 224, 224)


def test_bad_arguments():
    with pytest.raises(ValueError):
        SequenceDataset(_gen_source, streams=0, window=3)
    with pytest.raises(ValueError, match="no recordings"):
        recording_source([])
    with pytest.raises(ValueError, match="themes"):
        next(data_stream.stream(0, 0, themes=()))


def _corridor_rooms(n, **kw):
    # Corridor rooms are ~2.5 m wide: a drawn box wider than ~0.9 m plus its 0.8 m passage
    # finds no spot, so stream (2, 0)'s first room cannot be built.
    stream = data_stream.stream(2, 0, themes=("corridor",), steps_per_room=1, localization="grt", **kw)
    return [(s["world"], s["world_seed"], s["rooms_skipped"]) for _, s in zip(range(n), stream)]


def test_a_room_that_cannot_be_built_is_skipped_counted_and_logged(caplog):
    with caplog.at_level("WARNING", logger="fleetsim.data.stream"):
        first = _corridor_rooms(3)
    assert [skipped for *_, skipped in first] == [1, 1, 2]
    messages = [r.getMessage() for r in caplog.records]
    assert len(messages) == 2 and all("no spot" in m and "stream (2, 0)" in m for m in messages)
    assert not any(name in m for name, *_ in first for m in messages)   # skipped rooms are not yielded
    assert _corridor_rooms(3) == first                                  # same seed, same skips


def test_rooms_failing_in_a_row_end_the_stream():
    with pytest.raises(RuntimeError, match="1 generated rooms in a row could not be built"):
        _corridor_rooms(1, max_skips_in_a_row=0)
    with pytest.raises(ValueError, match="max_skips_in_a_row"):
        _corridor_rooms(1, max_skips_in_a_row=-1)
