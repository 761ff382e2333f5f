"""fleetsim.detector.nets: ConvLSTM semantics, streaming == sequence, model shapes; fleetsim.detector.grids.losses."""
import math

import pytest
import torch

from fleetsim.detector.grids import losses
from fleetsim.detector.nets import MODELS, NOT_IN_THESIS, SPECS, ConvLSTM, ConvLSTMCell, build, config, hard_sigmoid
from fleetsim.detector.nets.blocks import GridNet, GridNetConfig


def test_hard_sigmoid_is_keras2():
    x = torch.tensor([-10.0, -2.5, 0.0, 1.0, 2.5, 10.0])
    assert torch.allclose(hard_sigmoid(x), torch.tensor([0.0, 0.0, 0.5, 0.7, 1.0, 1.0]))


def test_cell_keras_initialisation():
    cell = ConvLSTMCell(2, 4)
    b = cell.input_conv.bias.detach()
    assert torch.all(b[4:8] == 1.0) and torch.all(b[:4] == 0) and torch.all(b[8:] == 0)
    assert cell.recurrent_conv.bias is None and cell.peephole is None
    w = cell.recurrent_conv.weight.detach().reshape(16, -1)      # orthogonal rows
    assert torch.allclose(w @ w.T, torch.eye(16), atol=1e-5)


def test_cell_matches_hand_computed_gates():
    torch.manual_seed(0)
    cell = ConvLSTMCell(1, 1, kernel_size=1, peepholes=True)
    with torch.no_grad():
        cell.input_conv.weight[:] = torch.tensor([0.5, -1.0, 2.0, 1.5]).view(4, 1, 1, 1)
        cell.input_conv.bias[:] = torch.tensor([0.1, 1.0, 0.0, -0.2])
        cell.recurrent_conv.weight[:] = torch.tensor([1.0, 0.5, -0.5, 0.25]).view(4, 1, 1, 1)
        cell.peephole[:] = torch.tensor([0.3, -0.4, 0.6]).view(3, 1, 1, 1)
    x, h, c = 0.8, 0.2, -0.5
    hs = lambda v: min(max(0.2 * v + 0.5, 0.0), 1.0)                    # noqa: E731
    i = hs(0.5 * x + 0.1 + 1.0 * h + 0.3 * c)
    f = hs(-1.0 * x + 1.0 + 0.5 * h - 0.4 * c)
    c_new = f * c + i * math.tanh(2.0 * x - 0.5 * h)
    o = hs(1.5 * x - 0.2 + 0.25 * h + 0.6 * c_new)
    h_new = o * math.tanh(c_new)
    t = lambda v: torch.full((1, 1, 1, 1), v)                           # noqa: E731
    out, (h2, c2) = cell(t(x), (t(h), t(c)))
    assert out.item() == pytest.approx(h_new, abs=1e-6) and c2.item() == pytest.approx(c_new, abs=1e-6)


@pytest.mark.parametrize("peepholes", [False, True])
def test_convlstm_streaming_equals_sequence(peepholes):
    torch.manual_seed(1)
    layer = ConvLSTM(2, 3, peepholes=peepholes, dropout=0.1, recurrent_dropout=0.05).eval()
    if peepholes:
        with torch.no_grad():
            layer.cell.peephole.normal_()
    x = torch.randn(2, 7, 2, 8, 8)
    reset = torch.zeros(2, 7, dtype=torch.bool)
    reset[1, 4] = True
    seq, _ = layer(x, reset=reset)
    state, steps = None, []
    for t in range(7):
        y, state = layer(x[:, t:t + 1], state, reset[:, t:t + 1])
        steps.append(y)
    assert torch.allclose(seq, torch.cat(steps, 1), atol=1e-6)
    # a reset equals starting a fresh stream there
    fresh, _ = layer(x[1:, 4:])
    assert torch.allclose(seq[1:, 4:], fresh, atol=1e-6)


@pytest.mark.parametrize("model", ["dyn-lstm", "cls"])
def test_model_streaming_equals_sequence(model):
    torch.manual_seed(2)
    net = build(model, "fast").eval()
    x = (torch.rand(1, 5, len(SPECS[model].inputs), 32, 32) > 0.9).float()
    seq, _ = net(x)
    state, steps = None, []
    for t in range(5):
        y, state = net(x[:, t:t + 1], state)
        steps.append(y)
    assert torch.allclose(seq, torch.cat(steps, 1), atol=1e-5)


@pytest.mark.parametrize("model", MODELS)
@pytest.mark.parametrize("preset", ["fast", "thesis"])
def test_model_shapes(model, preset):
    net = build(model, preset).eval()
    spec = SPECS[model]
    if model == "dyn-stack":
        x, want = torch.rand(2, 3, 1, 10, 541) * 30, (2, 3, 541)
    else:
        k = 3 if spec.head == "softmax" else 1
        x, want = torch.rand(2, 3, len(spec.inputs), 64, 64), (2, 3, k, 64, 64)
    with torch.no_grad():
        logits, state = net(x)
    assert tuple(logits.shape) == want
    p = net.probabilities(logits)
    if spec.head == "softmax":
        assert torch.allclose(p.sum(dim=2), torch.ones(2, 3, 64, 64), atol=1e-5)
    assert torch.all((p >= 0) & (p <= 1))
    assert bool(state) == net.recurrent


def test_not_in_thesis_table_covers_the_models():
    assert {row[0] for row in NOT_IN_THESIS} >= {"dyn-stack", "dyn-lstm", "dyn-map", "cls"}


def test_bad_config_names():
    with pytest.raises(ValueError, match="unknown model 'foo'"):
        config("foo", "fast")
    with pytest.raises(ValueError, match="unknown preset 'big'"):
        config("cls", "big")
    with pytest.raises(ValueError, match="lstm_at"):
        GridNetConfig(lstm_at="middle")
    with pytest.raises(ValueError, match="divisible by 8"):
        GridNet(GridNetConfig(encoder=(4, 4, 4)), 1, 1)(torch.zeros(1, 1, 1, 20, 20))
    with pytest.raises(ValueError, match="dropout"):
        ConvLSTM(1, 1, dropout=1.0)


def test_dif_is_scan_minus_map():
    net = build("dif")
    x = torch.zeros(1, 1, 2, 4, 4)
    x[0, 0, 0, 1, 1] = x[0, 0, 0, 2, 2] = 1        # two scan pixels
    x[0, 0, 1, 2, 2] = 1                          # one of them is in the map
    p = net.probabilities(net(x)[0])[0, 0, 0]
    assert p[1, 1] > 0.99 and p[2, 2] < 0.01 and p[0, 0] < 0.01


# ------------------------------------------------------------------ losses --
def test_binary_cross_entropy_hand_case():
    logits, y = torch.tensor([0.0, 2.0]), torch.tensor([1.0, 0.0])
    want = (math.log(2) + math.log(1 + math.e ** 2)) / 2
    assert losses.binary_cross_entropy(logits, y).item() == pytest.approx(want, rel=1e-6)
    want_pw = (3 * math.log(2) + math.log(1 + math.e ** 2)) / 2
    assert losses.binary_cross_entropy(logits, y, pos_weight=3.0).item() == pytest.approx(want_pw, rel=1e-6)


def test_weighted_categorical_cross_entropy_eq_5_1():
    # two pixels, three classes; softmax of zeros is 1/3 each
    logits = torch.zeros(3, 1, 2)
    target = torch.zeros(3, 1, 2)
    target[0, 0, 0] = 1          # pixel 0: background
    target[2, 0, 1] = 1          # pixel 1: class 2
    w = (1.0, 5.0, 10.0)
    want = (1.0 * math.log(3) + 10.0 * math.log(3)) / 2
    assert losses.weighted_categorical_cross_entropy(logits, target, w).item() == pytest.approx(want, rel=1e-6)
    with pytest.raises(ValueError, match="class weights"):
        losses.weighted_categorical_cross_entropy(logits, target, (1.0, 2.0))
    with pytest.raises(ValueError, match="differ in shape"):
        losses.weighted_categorical_cross_entropy(logits, target[:2], w)


def test_keras_decay_schedule():
    p = torch.nn.Parameter(torch.zeros(1))
    opt = torch.optim.Adam([p], lr=1e-4)
    sched = losses.keras_decay(opt, 1e-2)
    for _ in range(50):
        opt.step()
        sched.step()
    assert opt.param_groups[0]["lr"] == pytest.approx(1e-4 / (1 + 1e-2 * 50))
    assert opt.param_groups[0]["weight_decay"] == 0


def test_docs_list_every_value_not_in_the_thesis():
    from pathlib import Path
    doc = (Path(__file__).resolve().parent.parent / "docs" / "detector.md").read_text()
    for model, param, value, _ in NOT_IN_THESIS:
        assert f"| {model} | {param} | {value} |" in doc


def test_ablation_options_inputs_and_kernels(tmp_path):
    """Thesis Tables 6.1/6.2 ablations: another input representation, 5x5 convs; both
    survive a weights file."""
    import dataclasses

    from fleetsim.detector import weights
    from fleetsim.detector.grids.robot_grid import THESIS as GRID
    base = dataclasses.asdict(config("cls", "fast"))
    net = build("cls", "fast", arch={**base, "inputs": ("accumulated",), "conv_kernel": 5}).eval()
    assert net.spec.inputs == ("accumulated",) and SPECS["cls"].inputs == ("binary",)
    assert net.net.encoder[0][0].kernel_size == (5, 5)        # conv + batch norm (fast preset)
    with torch.no_grad():
        logits, _ = net(torch.rand(1, 2, 1, 64, 64))
    assert tuple(logits.shape) == (1, 2, 3, 64, 64)
    weights.save(tmp_path / "w.pt", net, "fast", GRID, "grt", {})
    back, _ = weights.load(tmp_path / "w.pt")
    assert back.spec.inputs == ("accumulated",) and back.config.conv_kernel == 5
    two = build("dyn-lstm", "fast", arch={**dataclasses.asdict(config("dyn-lstm", "fast")),
                                          "inputs": ("binary", "static_crop")})
    assert two.net.stem[0].in_channels == 2
    with pytest.raises(ValueError, match="grid representations"):
        build("cls", "fast", arch={**base, "inputs": ("stack",)})
    with pytest.raises(ValueError, match="conv_kernel"):
        build("cls", "fast", arch={**base, "conv_kernel": 4})


def test_trainer_arch_overrides_the_preset(tmp_path):
    from fleetsim.detector.grids.train import Trainer, TrainConfig
    tr = Trainer("dyn-lstm", "fast", "grt", tmp_path, lambda e: (lambda b: iter(())), TrainConfig(epochs=1),
                 arch={"lstm": (16, 16, 16)})
    assert tr.net.config.lstm == (16, 16, 16) and tr.net.config.stem == config("dyn-lstm", "fast").stem
