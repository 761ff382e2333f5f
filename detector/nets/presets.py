"""Named architecture presets: ``thesis`` (§4.3, §5.3, Tables 4.1/5.1) and ``fast`` (ours).

The thesis text gives layer types, dropout rates, the DYN-MAP width (32 filters, 5x5) and
the CLS output kernel (5x5); the filter counts of the other networks appear only in figures
missing from the text. :data:`NOT_IN_THESIS` lists every value we chose for the ``thesis``
presets. The ``fast`` presets are our design for a 2-core CPU: narrower layers, and the
ConvLSTMs at the 28x28 bottleneck (with U-Net skips), a stride-2 stem so the net runs at
112x112 and bilinearly up-samples its logits to the 224x224 grid, instead of recurrence at
224x224, and batch normalisation after every hidden convolution (measured here: with it a
fast CLS overfitting 200 samples put 20% of robot-disc pixels above 0.5 after 70 updates;
without it, none after 80); the fast DYN-STACK reads each scan's change against the current
one as a second channel (:class:`~fleetsim.detector.nets.models.DynStack`) — the thesis-shaped classifier costs ~100–220 ms per training sample here,
the fast one a small fraction of that.
"""
from __future__ import annotations

from fleetsim.core.errors import UnknownName
from fleetsim.detector.nets.blocks import GridNetConfig
from fleetsim.detector.nets.models import DynMapConfig, DynStackConfig
from fleetsim.detector.nets.points import PointNetConfig

PRESETS = {
    ("dyn-stack", "thesis"): DynStackConfig(channels=(32, 64, 128)),
    ("dyn-stack", "fast"): DynStackConfig(channels=(8, 16, 32), diff_scale_m=0.1),
    ("dyn-lstm", "thesis"): GridNetConfig(lstm=(16, 16), lstm_at="output", out_kernel=3),
    ("dyn-lstm", "fast"): GridNetConfig(stem=4, encoder=(8, 16), lstm=(16, 16), lstm_at="bottleneck",
                                        skips=True, out_kernel=3, norm=True),
    ("dyn-map", "thesis"): DynMapConfig(filters=32, kernel=5, out_kernel=3),
    ("dyn-map", "fast"): DynMapConfig(filters=4, kernel=5, out_kernel=3),
    ("cls", "thesis"): GridNetConfig(encoder=(32, 64, 128), middle=(128, 128), lstm=(16, 16),
                                     lstm_at="output", out_kernel=5),
    ("cls", "fast"): GridNetConfig(stem=4, encoder=(8, 16), middle=(16, 16), lstm=(16, 16),
                                   lstm_at="bottleneck", skips=True, out_kernel=5, norm=True),
}
PRESETS[("cls-ray", "thesis")] = PRESETS[("cls", "thesis")]
PRESETS[("cls-ray", "fast")] = PRESETS[("cls", "fast")]
PRESETS[("cls-points", "fast")] = PointNetConfig()     # ours: the thesis has no point detector

# (model, parameter, value, why): every value of a `thesis` preset the text does not give.
NOT_IN_THESIS = (
    ("dyn-stack", "channels", "32, 64, 128", "figure 4.7 only; doubled per pooling level"),
    ("dyn-stack", "kernel", "3x3 (1-D up-convs 3)", "figure 4.7 only"),
    ("dyn-stack", "pooling", "2x2 max, ceil; window averaged out after 3 levels", "text: 3 pools, up-sampling along beams only"),
    ("dyn-lstm", "ConvLSTM channels", "16, 16", "figure 4.9 only"),
    ("dyn-lstm", "kernels", "3x3 (ConvLSTM and output)", "figure 4.9 only"),
    ("dyn-map", "output kernel", "3x3", "text gives only the 32 x 5x5 first layer"),
    ("cls", "encoder channels", "32, 64, 128 (3x3, max-pool 2)", "figure 5.4 only"),
    ("cls", "middle convs", "2 x 128 (3x3)", "text: 'two convolutional layers in between'"),
    ("cls", "decoder", "nearest up-sampling x2 + 3x3 conv per level, no skips", "figure 5.4 only"),
    ("cls", "ConvLSTM channels", "16, 16 (3x3)", "figure 5.4 only"),
    ("all", "recurrent activation", "hard sigmoid, no peepholes", "Keras 2 ConvLSTM2D defaults (§6.1)"),
    ("all", "initialisation", "Glorot-uniform, orthogonal recurrent, forget bias 1", "Keras 2 defaults"),
    ("cls", "class weights (eq. 5.1)", "background 1, each robot class 10", "values not given"),
    ("all", "streams per batch", "1 (thesis batch size for stateful nets)", "Tables 4.1/5.1"),
    ("all", "truncated BPTT window", "10 steps", "not given; equals the accumulation window"),
)


def config(model: str, preset: str):
    """The architecture config of ``model`` under ``preset`` (``thesis`` or ``fast``)."""
    if (model, preset) not in PRESETS:
        models = sorted({m for m, _ in PRESETS})
        if model not in models:
            raise UnknownName(f"unknown model {model!r}; known: {', '.join(models)}")
        known = ", ".join(p for m, p in PRESETS if m == model)
        raise UnknownName(f"unknown preset {preset!r} for {model}; known: {known}")
    return PRESETS[(model, preset)]
