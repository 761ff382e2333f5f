"""Progress of simulation loops: a first step that compiles is announced and kept out of the
bar's estimate; a warm one is silent."""
import numba

from fleetsim import progress


def test_a_compiling_first_step_is_announced_and_a_warm_one_is_not(capsys):
    @numba.njit
    def kernel(x):               # never compiled before, not cached: step 0 compiles it
        return x + 1

    seen = []
    for k in progress.steps(4, "demo"):
        seen.append(kernel(k))
    err = capsys.readouterr().err
    assert seen == [1, 2, 3, 4]
    assert "demo: compiling, first run only" in err and "demo: compiled in" in err
    assert "1/4" in err                       # the bar starts after step 0
    for k in progress.steps(4, "again"):
        kernel(k)
    err = capsys.readouterr().err
    assert "compiling" not in err and "4/4" in err


def test_without_progress_it_is_a_plain_range(capsys):
    assert list(progress.steps(3, "quiet", enabled=False)) == [0, 1, 2]
    assert capsys.readouterr().err == ""
