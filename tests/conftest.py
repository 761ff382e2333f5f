import numpy as np
import pytest

from fleetsim import worlds
def box_room(width=10.0, height=8.0, obstacles=(), spawns=(), theme="lab", name="test_room"):
    """A closed rectangular room with its goal region 0.5 m inside the walls."""
    return worlds.world_from_dict({
        "name": name,
        "walls": [{"points": [[0, 0], [width, 0], [width, height], [0, height]], "closed": True,
                   "thickness": 0.2}],
        "obstacles": list(obstacles),
        "rooms": [{"name": "room", "theme": theme,
                   "region": [[0.5, 0.5], [width - 0.5, 0.5], [width - 0.5, height - 0.5], [0.5, height - 0.5]]}],
        "spawns": [{"pose": list(p)} for p in spawns],
    })


@pytest.fixture
def room():
    return box_room(obstacles=[{"type": "circle", "center": [3, 3], "radius": 0.3},
                               {"type": "box", "center": [7, 5], "size": [1.0, 2.0], "yaw": 0.3}])


@pytest.fixture
def rng():
    return np.random.default_rng(1234)


@pytest.fixture
def shipped_without(monkeypatch, tmp_path):
    """``shipped_without("cls-grt", ...)``: the shipped weights folder without the files of
    those stems, so a test of a "missing weights" row does not depend on what ships."""
    import fleetsim.detector.weights as w

    def make(*stems):
        folder = tmp_path / "shipped-subset"
        folder.mkdir(exist_ok=True)
        for f in w.SHIPPED_DIR.iterdir():
            if not f.name.startswith(stems) and not (folder / f.name).exists():
                (folder / f.name).symlink_to(f)
        monkeypatch.setattr(w, "SHIPPED_DIR", folder)
        return folder
    return make


def points_weights(tmp_path, cfg=None):
    """An untrained CLS-POINTS weights file (seeded) in ``tmp_path``: the plumbing, not the skill."""
    import dataclasses

    import torch

    from fleetsim.detector import weights
    from fleetsim.detector.grids.robot_grid import THESIS
    from fleetsim.detector.nets import build
    from fleetsim.detector.points.features import PointsConfig
    cfg = cfg or PointsConfig()
    torch.manual_seed(0)
    net = build("cls-points", "fast", arch={**dataclasses.asdict(build("cls-points").config),
                                            "n_classes": len(cfg.classes)})
    path = tmp_path / "points.pt"
    weights.save(path, net, "fast", THESIS, "ekf", {"trained_on": []}, {"points": dataclasses.asdict(cfg)})
    return path
