"""Every shipped world runs 60 simulated seconds with robots reaching goals, none stuck."""
import numpy as np
import pytest

from fleetsim import worlds
from fleetsim import World

STUCK_WINDOW_S = 5.0     # "no robot stays stuck for more than a few seconds"
STUCK_MOVE_M = 0.1


def _longest_stuck(track: np.ndarray, steps: int) -> int:
    """Number of windows of ``steps`` in which the mover stayed within STUCK_MOVE_M."""
    stuck = 0
    for i in range(0, len(track) - steps):
        window = track[i:i + steps]
        if np.max(np.hypot(*(window - window[0]).T)) < STUCK_MOVE_M:
            stuck += 1
    return stuck


@pytest.mark.parametrize("name", worlds.available())
def test_shipped_world_sixty_seconds(name):
    w = World(name, ("cob", "raw", "cob", "raw"), obstacles=("person", "cart"), seed=11)
    n = int(60.0 / w.period_s)
    tracks = {m.name: [m.pose[:2]] for m in w.movers}
    for _ in range(n):
        w.step()
        for m in w.movers:
            tracks[m.name].append(m.pose[:2])
    window = int(STUCK_WINDOW_S / w.period_s)
    for m in w.movers:
        assert m.navigator.goals_reached >= 1, f"{name}: {m.name} reached no goal in 60 s"
        stuck = _longest_stuck(np.array(tracks[m.name]), window)
        assert stuck == 0, f"{name}: {m.name} did not move {STUCK_MOVE_M} m for {STUCK_WINDOW_S} s"


def test_robots_stay_in_their_room():
    w = World("training_hall", ("cob", "raw"), room="lab", seed=1)
    lab = w.spec.room("lab")
    for _ in range(300):
        w.step()
        for r in w.robots:
            assert lab.contains(r.pose[:2])[0] or r.navigator.goal is None or lab.contains(r.navigator.goal)[0]
