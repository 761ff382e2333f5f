"""A robot's pose log: truth, estimate, covariance and what each update used, per step.

Written as CSV by ``fleetsim run`` (one row per robot per step) and read back by the
benchmarks and the cooperative layer.
"""
from __future__ import annotations

import csv
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from fleetsim.core.errors import UsageError
from fleetsim.localization.consistency import nees, pose_error

FIELDS = ("t", "robot", "x", "y", "yaw", "est_x", "est_y", "est_yaw",
          "cov_xx", "cov_xy", "cov_xyaw", "cov_yy", "cov_yyaw", "cov_yawyaw",
          "odom_x", "odom_y", "odom_yaw", "features", "associated", "correct", "nis", "nis_dof")
_UPPER = ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))


@dataclass
class PoseLog:
    """Per-step records of one robot (append with :meth:`add`)."""

    robot: str
    t: list = field(default_factory=list)
    truth: list = field(default_factory=list)
    estimate: list = field(default_factory=list)
    covariance: list = field(default_factory=list)
    odometry: list = field(default_factory=list)
    counts: list = field(default_factory=list)      # (features, associated, correct)
    nis: list = field(default_factory=list)         # (nis, dof)

    def add(self, t, truth, estimate, covariance, odometry, features=0, associated=0, correct=0,
            nis=float("nan"), nis_dof=0) -> None:
        self.t.append(float(t))
        self.truth.append(np.asarray(truth, float))
        self.estimate.append(np.asarray(estimate, float))
        self.covariance.append(np.asarray(covariance, float))
        self.odometry.append(np.asarray(odometry, float))
        self.counts.append((features, associated, correct))
        self.nis.append((nis, nis_dof))

    def arrays(self) -> dict[str, np.ndarray]:
        return {"t": np.array(self.t), "truth": np.array(self.truth).reshape(-1, 3),
                "estimate": np.array(self.estimate).reshape(-1, 3),
                "covariance": np.array(self.covariance).reshape(-1, 3, 3),
                "odometry": np.array(self.odometry).reshape(-1, 3),
                "counts": np.array(self.counts, int).reshape(-1, 3), "nis": np.array(self.nis).reshape(-1, 2)}

    def errors(self) -> np.ndarray:
        a = self.arrays()
        return pose_error(a["estimate"], a["truth"])

    def nees(self) -> np.ndarray:
        """NEES per step (NaN where the covariance is singular, e.g. GRT mode)."""
        a = self.arrays()
        out = np.full(len(a["t"]), np.nan)
        ok = np.linalg.det(a["covariance"]) > 0
        out[ok] = nees(self.errors()[ok], a["covariance"][ok])
        return out

    def rows(self):
        a = self.arrays()
        for k in range(len(a["t"])):
            cov = [a["covariance"][k][i, j] for i, j in _UPPER]
            yield [f"{a['t'][k]:.3f}", self.robot, *(f"{v:.6f}" for v in a["truth"][k]),
                   *(f"{v:.6f}" for v in a["estimate"][k]), *(f"{v:.6e}" for v in cov),
                   *(f"{v:.6f}" for v in a["odometry"][k]), *a["counts"][k].tolist(),
                   f"{a['nis'][k][0]:.4f}", int(a["nis"][k][1])]


def write_csv(logs: list[PoseLog], path: str | Path) -> Path:
    """All robots' logs in one CSV, rows ordered by time then robot."""
    path = Path(path)
    rows = [r for log in logs for r in log.rows()]
    rows.sort(key=lambda r: (float(r[0]), r[1]))
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(FIELDS)
        w.writerows(rows)
    return path


def read_csv(path: str | Path) -> dict[str, PoseLog]:
    """Read a pose log CSV back into one :class:`PoseLog` per robot."""
    path = Path(path)
    logs: dict[str, PoseLog] = {}
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = set(FIELDS) - set(reader.fieldnames or ())
        if missing:
            raise UsageError(f"{path}: not a fleetsim pose log, missing columns {sorted(missing)}")
        for line, row in enumerate(reader, start=2):
            try:
                cov = np.zeros((3, 3))
                for (i, j), name in zip(_UPPER, FIELDS[8:14]):
                    cov[i, j] = cov[j, i] = float(row[name])
                log = logs.setdefault(row["robot"], PoseLog(row["robot"]))
                log.add(float(row["t"]), [float(row[k]) for k in ("x", "y", "yaw")],
                        [float(row[k]) for k in ("est_x", "est_y", "est_yaw")], cov,
                        [float(row[k]) for k in ("odom_x", "odom_y", "odom_yaw")],
                        int(row["features"]), int(row["associated"]), int(row["correct"]),
                        float(row["nis"]), int(row["nis_dof"]))
            except (TypeError, ValueError) as err:
                raise UsageError(f"{path}: line {line}: {err}") from None
    return logs
