"""fleetsim.detector.grids.train / fleetsim.detector.weights: a tiny run learns; checkpoints resume; bad weights files."""
import itertools

import numpy as np
import pytest
import torch

from fleetsim.detector import weights
from fleetsim.detector.grids.robot_grid import THESIS as THESIS_GRID, GridConfig
from fleetsim.detector.nets import build
from fleetsim.detector.grids.train import Trainer, TrainConfig, train_preset
from fleetsim.data.stream import stream


SMALL = GridConfig(size_px=64, resolution_m=0.1)     # a coarse grid keeps the toy runs fast


@pytest.fixture(scope="module")
def toy_samples():
    """Two short streams of one generated room each, replayed every epoch (a toy set)."""
    return [list(itertools.islice(stream(3, b, steps_per_room=60), 60)) for b in range(2)]


def _factory(samples):
    return lambda epoch: (lambda b: iter(samples[b]))


def test_tiny_training_run_learns_dynamic_pixels(tmp_path, toy_samples):
    cfg = TrainConfig(epochs=8, samples_per_stream=60, streams=2, window=10, lr=3e-2, pos_weight=5.0)
    tr = Trainer("dyn-map", "fast", "grt", tmp_path, _factory(toy_samples), cfg, grid=SMALL)
    hist = tr.fit(progress=False)
    assert hist[-1]["train_loss"] < 0.7 * hist[0]["train_loss"]
    # beats chance: it ranks dynamic scan pixels far above static ones (a single frame cannot
    # tell an unmapped static object from a robot, so a threshold-free criterion)
    from fleetsim.detector.grids.datasets import SequenceDataset, stream_batches
    batch = next(stream_batches(SequenceDataset(_factory(toy_samples)(0), 2, 60, ("binary", "static_crop"),
                                                ("fully_pixels",), SMALL, localization="grt")))
    with torch.no_grad():
        p = tr.net.probabilities(tr.net.eval()(batch["inputs"])[0])[:, :, 0]
    dynamic = batch["fully_pixels"].bool()
    static = (batch["inputs"][:, :, 0] > 0) & ~dynamic
    assert p[dynamic].mean() > 5 * p[static].mean()
    # every (world, seed) seen is recorded
    assert tr._meta()["trained_on"] == sorted({(s["world"], s["world_seed"]) for st in toy_samples for s in st
                                               if s["episode_start"]})


def test_checkpoint_resume_continues(tmp_path, toy_samples):
    cfg = TrainConfig(epochs=2, samples_per_stream=20, streams=2, window=10, lr=1e-3)
    a = Trainer("dyn-map", "fast", "ekf", tmp_path, _factory(toy_samples), cfg, grid=SMALL)
    a.fit(progress=False)
    b = Trainer("dyn-map", "fast", "ekf", tmp_path, _factory(toy_samples), TrainConfig(**{**cfg.__dict__, "epochs": 3}),
                grid=SMALL)
    assert b.resume() and b.epoch == 2 and len(b.history) == 2
    b.fit(progress=False)
    assert b.epoch == 3 and (tmp_path / "log.csv").read_text().count("\n") == 4
    for pa, pb in zip(a.net.parameters(), b.net.parameters()):
        assert not torch.equal(pa, pb)                      # it trained on


def test_cls_two_phase_schedule(tmp_path, toy_samples):
    cfg = TrainConfig(epochs=2, phase1_epochs=1, samples_per_stream=10, streams=2, window=5)
    hist = Trainer("cls", "fast", "ekf", tmp_path, _factory(toy_samples), cfg, grid=SMALL).fit(progress=False)
    assert [h["phase"] for h in hist] == ["robot-only", "full"]


def test_presets_and_bad_config():
    assert train_preset("cls", "thesis").phase1_epochs == 50 and train_preset("cls", "thesis").lr == 1e-4
    assert train_preset("dyn-stack", "thesis").streams == 20
    with pytest.raises(ValueError, match="no training"):
        train_preset("dif", "fast")
    with pytest.raises(ValueError, match="phase1_epochs"):
        TrainConfig(epochs=2, phase1_epochs=3)


def test_weights_errors(tmp_path):
    with pytest.raises(weights.WeightsError, match="does not exist"):
        weights.load(tmp_path / "nope.pt")
    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"not a torch file")
    with pytest.raises(weights.WeightsError, match="not readable"):
        weights.load(bad)
    torch.save({"hello": 1}, tmp_path / "other.pt")
    with pytest.raises(weights.WeightsError, match="not a fleetsim-detector/1"):
        weights.load(tmp_path / "other.pt")
    from fleetsim.detector.grids.robot_grid import THESIS
    good = tmp_path / "cls.pt"
    weights.save(good, build("cls", "fast"), "fast", THESIS, "ekf", {"trained_on": []})
    with pytest.raises(weights.WeightsError, match="holds a model 'cls', not 'dyn-lstm'"):
        weights.load(good, model="dyn-lstm")
    blob = torch.load(good, weights_only=False)
    blob["state_dict"].pop(next(iter(blob["state_dict"])))
    torch.save(blob, tmp_path / "broken.pt")
    with pytest.raises(weights.WeightsError, match="does not fit"):
        weights.load(tmp_path / "broken.pt")
    net, blob = weights.load(good, model="cls", localization="ekf")
    assert not net.training and blob["preset"] == "fast"


def test_cli_train_refuses_to_overwrite_and_eval_names_missing_weights(tmp_path, capsys):
    from fleetsim.cli import main
    out = tmp_path / "run"
    out.mkdir()
    weights.save(out / "last.pt", build("dyn-map", "fast"), "fast", THESIS_GRID, "ekf", {"trained_on": []})
    assert main(["train", "--model", "dyn-map", "--out", str(out), "--epochs", "1"]) == 2
    assert "pass --resume" in capsys.readouterr().err
    assert main(["eval", "--model", "cls", "--weights", str(tmp_path / "none.pt"), "--world", "machine_room",
                 "--minutes", "0.01", "--no-progress"]) == 2
    assert "none.pt does not exist" in capsys.readouterr().err
    assert main(["eval", "--model", "dyn-map", "--free-space", "--world", "machine_room", "--minutes", "0.01",
                 "--no-progress"]) == 2
    assert "free-space check filters a classifier's hypotheses" in capsys.readouterr().err


def test_training_on_preprocessed_input(tmp_path, toy_samples):
    from fleetsim.detector.grids.preprocess import DynamicGate
    gate = DynamicGate(build("dif"), SMALL)
    cfg = TrainConfig(epochs=1, samples_per_stream=10, streams=2, window=5)
    tr = Trainer("cls", "fast", "ekf", tmp_path, _factory(toy_samples), cfg, grid=SMALL, preprocess=gate)
    assert tr._input_kinds == ("binary", "binary", "static_crop")
    assert np.isfinite(tr.fit(progress=False)[0]["train_loss"])
    with pytest.raises(ValueError, match="feeds a classifier"):
        Trainer("dyn-map", "fast", "ekf", tmp_path, _factory(toy_samples), cfg, grid=SMALL, preprocess=gate)


@pytest.mark.parametrize("model", ["cls", "dyn-lstm"])
def test_thesis_preset_smoke_training_step(tmp_path, toy_samples, model):
    cfg = TrainConfig(epochs=1, samples_per_stream=2, streams=1, window=2)      # thesis: 1 stream
    hist = Trainer(model, "thesis", "grt", tmp_path, _factory(toy_samples), cfg, grid=SMALL).fit(progress=False)
    assert np.isfinite(hist[0]["train_loss"])


@pytest.fixture(scope="module")
def standing_samples():
    """Two short streams of a standing scanner robot (DYN-STACK's data), replayed every epoch."""
    return [list(itertools.islice(stream(3, b, steps_per_room=80, standing_ego=True), 80)) for b in range(2)]


def test_fast_dyn_stack_learns_moving_beams(tmp_path, standing_samples):
    """The fast DYN-STACK, with its scan-change channel, ranks beams on moving objects far
    above the rest after a few dozen updates (with ranges alone it learned only the prior)."""
    cfg = TrainConfig(epochs=8, samples_per_stream=80, streams=2, window=10, lr=1e-2)
    tr = Trainer("dyn-stack", "fast", "grt", tmp_path, _factory(standing_samples), cfg)
    tr.fit(progress=False)
    from fleetsim.detector.grids.datasets import SequenceDataset, stream_batches
    batch = next(stream_batches(SequenceDataset(_factory(standing_samples)(0), 2, 80, ("stack",), ("semi_beams",),
                                                localization="grt")))
    with torch.no_grad():
        p = torch.sigmoid(tr.net.eval()(batch["inputs"])[0])
    moving = batch["semi_beams"].bool()
    assert moving.sum() > 100 and p[moving].mean() > 5 * p[~moving].mean()


def test_fine_tuning_keeps_the_base_models_architecture(tmp_path, standing_samples):
    """A base file from before a preset changed (the 1-channel DYN-STACK) still fine-tunes:
    the trainer takes the file's architecture, not today's preset."""
    old = build("dyn-stack", "fast", arch={"channels": (8, 16, 32), "kernel": 3, "dropout": 0.1,
                                            "range_scale_m": 30.0, "diff_scale_m": None})
    base = tmp_path / "old.pt"
    weights.save(base, old, "fast", THESIS_GRID, "ekf", {"trained_on": [["gen_x", 1]]})
    cfg = TrainConfig(epochs=1, samples_per_stream=10, streams=2, window=10, lr=1e-4)
    tr = Trainer("dyn-stack", "fast", "ekf", tmp_path / "ctd", _factory(standing_samples), cfg, init_from=base)
    assert tr.net.down[0].in_channels == 1 and tr.net.config.diff_scale_m is None
    assert ("gen_x", 1) in tr.seen
    tr.fit(progress=False)
    assert not torch.equal(tr.net.down[0].weight, old.down[0].weight)          # it trained
    with pytest.raises(ValueError, match="arch cannot be changed"):
        Trainer("dyn-stack", "fast", "ekf", tmp_path / "x", _factory(standing_samples), cfg, init_from=base,
                arch={"channels": (4, 8, 16)})


def test_arch_flag_widens_the_net_and_names_bad_fields(tmp_path, toy_samples):
    """``fleetsim train --arch`` replaces preset fields; the weights file loads as that net;
    an unknown field or a malformed item is named."""
    from fleetsim.data.training import parse_arch
    arch = parse_arch("stem=6,encoder=12:24,norm=true,dropout=0.2,lstm_at=bottleneck")
    assert arch == {"stem": 6, "encoder": (12, 24), "norm": True, "dropout": 0.2, "lstm_at": "bottleneck"}
    cfg = TrainConfig(epochs=1, samples_per_stream=4, streams=1, window=2, lr=1e-3)
    tr = Trainer("cls", "fast", "grt", tmp_path / "w", _factory(toy_samples), cfg, arch=arch)
    tr.fit(progress=False)
    net, _ = weights.load(tr.export(tmp_path / "w.pt"), model="cls")
    assert net.config.stem == 6 and net.config.encoder == (12, 24)
    with pytest.raises(ValueError, match="unknown field.*widht"):
        Trainer("cls", "fast", "grt", tmp_path / "x", _factory(toy_samples), cfg, arch={"widht": 3})
    with pytest.raises(ValueError, match="KEY=VALUE.*'stem'"):
        parse_arch("stem")
