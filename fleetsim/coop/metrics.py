"""Scores of cooperative-localization runs over seeds (with vs without cooperation).

For runs of one scenario, detector and fusion rule over seeds (:class:`~fleetsim.coop.runner.CoopRun`):

* ``rmse_m`` / ``heading_rmse_rad`` per robot — pooled over every step of every seed;
  ``rmse_over_time_m`` / ``heading_rmse_over_time_rad`` — per robot, the RMSE across
  seeds at each second (times in ``rmse_over_time_t_s``);
* ``mean_nees`` — Monte-Carlo NEES (3 dof): the seed-averaged NEES per step, averaged over
  time, judged against ``nees_band``, the 95% band of χ²(seeds·3)/seeds
  (:func:`fleetsim.localization.consistency.monte_carlo_nees`); covariance intersection is
  conservative by design, so for it only the upper bound applies;
* ``sigma_over_time_m`` per robot — the filter's own position uncertainty at each second,
  ``sqrt(trace(P_xy))`` root-mean-squared across seeds: the 1-sigma radius to set beside
  ``rmse_over_time_m`` (a consistent filter's RMSE stays near it; ``fleetsim coop --out``
  plots twice it as the 2-sigma bound);
* ``accepted`` / ``wrong_associations`` per robot — hypotheses fused into that robot, and
  of them those that came from another robot or from none;
* ``rmse_after_first_view_m`` per robot — pooled over the steps from the first step
  in which another robot saw it to the end of each run (runs in which it was never seen
  left out; ``None`` if none saw it): the part of a run that cooperation can act on;
* ``lost_fraction`` — fraction of steps with a position error above ``LOST_M`` (0.5 m);
* ``wrong_associations`` — accepted hypotheses fused into a robot other than the one
  they came from (a false positive fused into anyone is wrong too), split into
  ``wrong_false_positives`` (from no fleet member) and ``wrong_confusions`` (from another
  fleet member: the twin, in ``corridor-twins``);
* ``diverged_runs`` — runs in which some robot ends (mean over the last second) with a
  position error above ``DIVERGED_M`` (1 m) *and* a position NEES (2 dof) above the
  χ²(2) 0.999 quantile (13.8): far off and sure of it, the filter no longer recovers —
  what a wrong association, or an EKF's own wrong landmark match, leaves behind.

The scenario's ``target`` robot gives ``target_rmse_m``, ``target_rmse_after_first_view_m``,
``mean_nees`` and ``lost_fraction``; with several target robots (``warehouse-mixed``: the
dead-reckoning ones) these are their means, without a target fleet means (over robots). A few diverged
runs dominate every mean, so ``excluding_diverged`` repeats ``target_rmse_m``, ``rmse_m``
and ``mean_nees`` (with its own band) over the runs that did not diverge.
"""
from __future__ import annotations

from collections import Counter

import numpy as np
from scipy.stats import chi2

from fleetsim.localization.consistency import chi2_band, monte_carlo_nees, nees, pose_error

LOST_M = 0.5
DIVERGED_M = 1.0
DIVERGED_NEES = float(chi2.ppf(0.999, 2))


def errors(run) -> tuple[np.ndarray, np.ndarray]:
    """Pose errors (R, T, 3) (heading wrapped) and NEES (R, T) of one run."""
    e = pose_error(run.estimate, run.truth)
    return e, nees(e, run.covariance)


def diverged(run, last_s: float = 1.0) -> list[str]:
    """Robots of ``run`` that diverged (module docstring)."""
    k = max(1, int(round(last_s / np.median(np.diff(run.t))))) if len(run.t) > 1 else 1
    e = pose_error(run.estimate[:, -k:], run.truth[:, -k:])
    dist = np.hypot(e[..., 0], e[..., 1]).mean(axis=1)
    pos_nees = nees(e[..., :2], run.covariance[:, -k:, :2, :2]).mean(axis=1)
    return [name for name, d, q in zip(run.robots, dist, pos_nees) if d > DIVERGED_M and q > DIVERGED_NEES]


def summarize(runs) -> dict:
    """The scores of runs of one setup over seeds (module docstring); JSON-ready."""
    out = _scores(runs)
    kept = [r for r in runs if r.seed not in out["diverged_seeds"]]
    out["excluding_diverged"] = {"runs": len(kept)}
    if kept:
        rest = out if len(kept) == len(runs) else _scores(kept)
        out["excluding_diverged"].update({k: rest[k] for k in ("target_rmse_m", "rmse_m", "mean_nees", "nees_band")})
    return out


def _scores(runs) -> dict:
    if not runs:
        raise ValueError("summarize: no runs")
    first = runs[0]
    for r in runs[1:]:
        if (r.scenario, r.detector, r.fusion, r.robots, len(r.t)) != \
                (first.scenario, first.detector, first.fusion, first.robots, len(first.t)):
            raise ValueError(f"summarize: runs differ in setup ({r.scenario}/{r.detector}/{r.fusion}, "
                             f"{len(r.t)} steps vs {first.scenario}/{first.detector}/{first.fusion}, {len(first.t)})")
    err, nees_all = zip(*(errors(r) for r in runs))
    err, nees_all = np.stack(err), np.stack(nees_all)           # (S, R, T, 3), (S, R, T)
    dist = np.hypot(err[..., 0], err[..., 1])
    var_xy = np.stack([r.covariance[..., 0, 0] + r.covariance[..., 1, 1] for r in runs])   # (S, R, T)
    per_robot = {}
    period = float(np.median(np.diff(first.t))) if len(first.t) > 1 else 1.0
    every = max(1, int(round(1.0 / period)))
    for i, name in enumerate(first.robots):
        judged = monte_carlo_nees(nees_all[:, i])
        per_robot[name] = {
            "rmse_m": float(np.sqrt(np.mean(dist[:, i] ** 2))),
            "heading_rmse_rad": float(np.sqrt(np.mean(err[:, i, :, 2] ** 2))),
            "mean_nees": judged["mean_nees"], "nees_fraction_above_band": judged["fraction_above_band"],
            "lost_fraction": float(np.mean(dist[:, i] > LOST_M)),
            "in_view_fraction": float(np.mean([r.in_view_steps[name] / len(r.t) for r in runs])),
            "rmse_after_first_view_m": _rmse_after_view([d[i, r.first_view_step[name]:] for d, r in zip(dist, runs)
                                                         if name in r.first_view_step]),
            "rmse_over_time_m": np.sqrt(np.mean(dist[:, i, every - 1::every] ** 2, axis=0)).tolist(),
            "heading_rmse_over_time_rad": np.sqrt(np.mean(err[:, i, every - 1::every, 2] ** 2, axis=0)).tolist(),
            "sigma_over_time_m": np.sqrt(np.mean(var_xy[:, i, every - 1::every], axis=0)).tolist(),
            "accepted": sum(r.accepted_into[name] for r in runs),
            "wrong_associations": sum(r.wrong_into[name] for r in runs),
        }
    target = first.target

    def pick(key):
        if isinstance(target, str):
            return per_robot[target][key]
        chosen = per_robot.values() if target is None else [per_robot[n] for n in target]
        values = [v[key] for v in chosen if v[key] is not None]
        return float(np.mean(values)) if values else None

    rejected = sum((r.rejected for r in runs), Counter())
    accepted = sum(r.accepted for r in runs)
    wrong = sum(r.wrong for r in runs)
    false_positives = sum(r.wrong_false_positive for r in runs)
    diverged_runs = [r.seed for r in runs if diverged(r)]
    return {
        "scenario": first.scenario, "detector": first.detector, "fusion": first.fusion,
        "seeds": [r.seed for r in runs], "target": list(target) if isinstance(target, tuple) else target,
        "target_rmse_m": pick("rmse_m"), "target_rmse_after_first_view_m": pick("rmse_after_first_view_m"),
        "rmse_m": float(np.mean([v["rmse_m"] for v in per_robot.values()])),
        "heading_rmse_rad": pick("heading_rmse_rad"),
        "mean_nees": pick("mean_nees"), "nees_band": list(chi2_band(len(runs), 3)),
        "lost_fraction": pick("lost_fraction"), "in_view_fraction": pick("in_view_fraction"),
        "hypotheses": sum(r.hypotheses for r in runs), "accepted": accepted,
        "rejected": dict(sorted(rejected.items())),
        "wrong_associations": wrong, "wrong_association_fraction": wrong / accepted if accepted else 0.0,
        "wrong_false_positives": false_positives, "wrong_confusions": wrong - false_positives,
        "diverged_runs": len(diverged_runs), "diverged_seeds": diverged_runs,
        "rmse_over_time_t_s": [float(t) for t in first.t[every - 1::every]],
        "robots": per_robot,
    }


def _rmse_after_view(tails: list[np.ndarray]) -> float | None:
    """Position RMSE pooled over the steps of each run from its first view on."""
    return float(np.sqrt(np.mean(np.concatenate(tails) ** 2))) if tails else None
