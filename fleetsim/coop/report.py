"""Pictures and tables of a cooperative run with vs without fusion (``fleetsim coop --out``).

:func:`coop_png` draws, for each target robot (the dead-reckoning ones in
``warehouse-mixed``), its position RMSE over time across seeds beside the filter's own
2-sigma bound (twice :data:`sigma_over_time_m <fleetsim.coop.metrics>`), one line pair per
fusion rule: where cooperation works, the fused RMSE stays low and inside its bound.
:func:`robot_table` is the per-robot table ``fleetsim coop`` prints for a comparison.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

RULE_NAMES = {"none": "without cooperation", "ekf": "with cooperation (naive EKF update)",
              "ci": "with cooperation (covariance intersection)"}
RULE_COLORS = {"none": "0.45", "ekf": "tab:orange", "ci": "tab:blue"}


def panel_robots(summary: dict) -> list[str]:
    """The robots a picture shows: the scenario's target robots, or every robot."""
    target = summary["target"]
    if target is None:
        return list(summary["robots"])
    return [target] if isinstance(target, str) else list(target)


def coop_png(results: dict[str, dict], path: str | Path, title: str = "") -> Path:
    """One panel per target robot: RMSE (solid) and 2-sigma bound (dashed) over time for
    each fusion rule of ``results`` ({rule: summary of :func:`fleetsim.coop.metrics.summarize`})."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    first = next(iter(results.values()))
    names = panel_robots(first)
    t = np.asarray(first["rmse_over_time_t_s"])
    fig, axes = plt.subplots(len(names), 1, figsize=(8, 2.6 * len(names) + 0.6), sharex=True, squeeze=False)
    for ax, name in zip(axes[:, 0], names):
        for rule, summary in results.items():
            r = summary["robots"][name]
            color = RULE_COLORS.get(rule, "k")
            ax.plot(t, r["rmse_over_time_m"], "-", color=color, lw=1.6,
                    label=f"{RULE_NAMES.get(rule, rule)}: RMSE {r['rmse_m']:.3f} m")
            ax.plot(t, 2 * np.asarray(r["sigma_over_time_m"]), "--", color=color, lw=1.0,
                    label=f"{RULE_NAMES.get(rule, rule)}: 2σ bound")
        ax.set_ylabel("position error (m)")
        ax.set_title(name, loc="left", fontsize=10)
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="upper left")
    axes[-1, 0].set_xlabel("time (s)")
    seeds = first["seeds"]
    fig.suptitle(title or f"{first['scenario']}, {first['detector']} detector, "
                 f"{len(seeds)} seed{'s' if len(seeds) > 1 else ''}: RMSE across seeds", fontsize=11)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def robot_table(results: dict[str, dict], localization: dict[str, str]) -> list[str]:
    """Markdown lines: each robot's errors under each fusion rule (``localization``: robot
    name -> its pose source), target robots starred, and a line per rule with the targets'
    RMSE against the first rule's."""
    first = next(iter(results.values()))
    targets = set(panel_robots(first)) if first["target"] is not None else set()
    band = first["nees_band"]
    lines = [f"Each robot's pose error over {len(first['seeds'])} seed(s), per fusion rule "
             f"({', '.join(f'{k} = {RULE_NAMES.get(k, k)}' for k in results)}); * marks the robots "
             f"cooperation is for. NEES: 3 dof, consistent inside [{band[0]:.2f}, {band[1]:.2f}].",
             "| robot | localization | fusion | position RMSE (m) | heading RMSE (deg) | NEES "
             "| detections fused into it | of them wrong |",
             "|---|---|---|---|---|---|---|---|"]
    for name in first["robots"]:
        for rule, summary in results.items():
            r = summary["robots"][name]
            lines.append(f"| {name}{' *' if name in targets else ''} | {localization[name]} | {rule} "
                         f"| {r['rmse_m']:.3f} | {np.degrees(r['heading_rmse_rad']):.2f} | {r['mean_nees']:.2f} "
                         f"| {r['accepted']} | {r['wrong_associations']} |")
    base_rule, base = next(iter(results.items()))
    for rule, summary in list(results.items())[1:]:
        a, b = base["target_rmse_m"], summary["target_rmse_m"]
        lines.append(f"{'target robots' if targets else 'fleet'}: position RMSE {a:.3f} m {base_rule}, {b:.3f} m "
                     f"{rule} ({100 * (b - a) / a:+.0f}%); wrong associations "
                     f"{summary['wrong_associations']} of {summary['accepted']} fused; "
                     f"diverged runs {summary['diverged_runs']}")
    return lines
