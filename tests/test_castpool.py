"""Sweeps shared among threads (fleetsim.sim.castpool): the same bits for any thread count,
errors handed back, bad settings refused."""
import multiprocessing
import threading

import numba as nb
import numpy as np
import pytest

from fleetsim import World, preset
from fleetsim.sim import castpool
from fleetsim.envs import fleet_v0
from fleetsim.sim.raycast import DynamicGeometry, StaticIndex, _take_next, cast


@pytest.fixture
def threads():
    """Restores the process' thread count after a test that changes it."""
    before = castpool.scan_threads()
    yield castpool.set_scan_threads
    castpool.set_scan_threads(before)


def _episode(n_steps: int):
    env = fleet_v0.parallel_env(world="warehouse", robots=("cob", "raw", "cob", "agv"), localization="ekf")
    obs, _ = env.reset(seed=3)
    rng = np.random.default_rng(3)
    out = [obs]
    for _ in range(n_steps):
        obs, *_ = env.step({a: rng.uniform(-1, 1, 3).astype(np.float32) for a in env.agents})
        out.append(obs)
    env.close()
    return out


def test_an_episode_is_the_same_bit_for_bit_on_one_two_or_three_threads(threads):
    runs = []
    for n in (1, 2, 3):
        threads(n)
        runs.append(_episode(15))
    for other in runs[1:]:
        for a, b in zip(runs[0], other):
            for agent in a:
                for key in a[agent]:
                    np.testing.assert_array_equal(a[agent][key], b[agent][key], err_msg=f"{agent} {key}")


def test_many_one_beam_rays_split_like_sweeps(threads):
    rng = np.random.default_rng(0)
    segs = rng.uniform(-10, 10, (300, 4))
    index = StaticIndex.build(segs, np.arange(300), np.zeros((0, 3)), [])
    n = 3 * castpool.MIN_SPLIT_BEAMS
    args = (index, DynamicGeometry.empty(), np.ones(300), rng.uniform(-5, 5, n), rng.uniform(-5, 5, n),
            rng.uniform(-np.pi, np.pi, n), np.full(n, 0.2), np.zeros(n), np.full(n, -1), 30.0)
    threads(1)
    t1, o1 = cast(*args)
    threads(2)
    t2, o2 = cast(*args)
    np.testing.assert_array_equal(t1, t2)
    np.testing.assert_array_equal(o1, o2)
    assert np.isfinite(t1).mean() > 0.5           # the rays hit something: the test compares hits


def test_an_error_in_a_worker_reaches_the_caller_and_the_pool_still_works(threads):
    threads(2)
    seen = []

    def fn(part, parts, flag):
        if part == 1:
            raise RuntimeError("part 1 failed")
        seen.append(part)
        flag[0] = 1

    with pytest.raises(RuntimeError, match="part 1 failed"):
        castpool.split_run(fn, items=2, beams=castpool.MIN_SPLIT_BEAMS)
    done = []
    castpool.split_run(lambda part, parts, flag: (done.append(part), flag.__setitem__(0, 1)), 2,
                       castpool.MIN_SPLIT_BEAMS)
    assert seen == [0] and sorted(done) == [0, 1]


def test_small_jobs_stay_on_the_calling_thread(threads):
    threads(2)
    parts = []
    castpool.split_run(lambda part, n, flag: parts.append((part, n)), items=2, beams=castpool.MIN_SPLIT_BEAMS - 1)
    assert parts == [(0, 1)]


@pytest.mark.parametrize("bad", [0, -1, 1.5, True, "2"])
def test_set_scan_threads_refuses_non_positive_integers(bad):
    with pytest.raises(ValueError, match="positive integer"):
        castpool.set_scan_threads(bad)


@pytest.mark.parametrize("bad", ["0", "two", ""])
def test_a_bad_environment_variable_is_named(monkeypatch, bad):
    monkeypatch.setenv(castpool.ENV_VAR, bad)
    with pytest.raises(ValueError, match=castpool.ENV_VAR):
        castpool._default_threads()


def test_the_environment_variable_sets_the_default(monkeypatch):
    monkeypatch.setenv(castpool.ENV_VAR, "3")
    assert castpool._default_threads() == 3


def _scan_in_child(queue):
    world = World("warehouse", ("cob", "raw", "cob"), preset("default"), seed=1)
    queue.put(np.concatenate([s.ranges for s, _ in world.scan()]))


def test_a_forked_child_starts_its_own_workers(threads):
    threads(2)
    world = World("warehouse", ("cob", "raw", "cob"), preset("default"), seed=1)
    parent = np.concatenate([s.ranges for s, _ in world.scan()])     # starts the parent's worker
    ctx = multiprocessing.get_context("fork")
    q = ctx.Queue()
    p = ctx.Process(target=_scan_in_child, args=(q,))
    p.start()
    child = q.get(timeout=120)
    p.join(timeout=60)
    assert p.exitcode == 0
    np.testing.assert_array_equal(parent, child)


@nb.njit(nogil=True)
def _take_all(counter, n, out):
    while True:
        k = _take_next(counter)
        if k >= n:
            return
        out[k] += 1


def test_threads_sharing_the_scanner_counter_take_every_index_once():
    """The atomic counter the sweep kernels share (``raycast._take_next``): two threads
    taking indices at once get each one exactly once."""
    n = 2_000_000
    counter, taken = np.zeros(1, np.int64), np.zeros((2, n), np.int64)   # one row per thread
    _take_all(np.zeros(1, np.int64), 1, np.zeros(1, np.int64))         # compile first
    threads = [threading.Thread(target=_take_all, args=(counter, n, row)) for row in taken]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert (taken.sum(axis=0) == 1).all() and taken.sum(axis=1).min() > 0


def test_the_pool_backs_off_while_its_worker_hands_back_late():
    """A worker that hands back later than the caller's own share, STRIKES times in a row,
    sends the pool to the calling thread alone for BACKOFF_CALLS calls (then twice as many
    after a failed retry); one prompt hand-back resets it."""
    import threading
    import time
    pool = castpool._Pool(2)
    seen, late = [], [True]
    caller, worker = threading.Event(), threading.Event()

    def fn(k, parts, flag):
        if k == 0:
            seen.append(parts)
            if parts > 1 and not late[0]:      # a prompt worker is done before the caller's share
                worker.wait(1.0)
                time.sleep(0.002)
            caller.set()
        else:
            if late[0]:                        # a late one hands back 10 ms after it
                caller.wait(1.0)
                time.sleep(0.01)
            worker.set()
        flag[0] = 1

    def calls(n):
        for _ in range(n):
            caller.clear()
            worker.clear()
            pool.run(fn, 2)

    try:
        calls(castpool.STRIKES + castpool.BACKOFF_CALLS)
        assert seen == [2] * castpool.STRIKES + [1] * castpool.BACKOFF_CALLS
        seen.clear()
        calls(castpool.STRIKES + 2 * castpool.BACKOFF_CALLS)        # the retry is late too
        assert seen == [2] * castpool.STRIKES + [1] * (2 * castpool.BACKOFF_CALLS)
        late[0] = False
        seen.clear()
        calls(castpool.STRIKES + 1)
        assert seen == [2] * (castpool.STRIKES + 1) and pool._backoff == castpool.BACKOFF_CALLS
    finally:
        pool.stop()
