"""What a step of the world gives out: each robot's published observation
(:class:`RobotObservation`) and the wall-clock time of the step's phases (:class:`StepTimes`)."""
from __future__ import annotations

from collections import Counter
from dataclasses import dataclass
from functools import cached_property

from fleetsim.core.scan import Mount, Scan, ScanTruth
from fleetsim.localization import fuse_scans
from fleetsim.sim.localizer import PoseEstimate
from fleetsim.sim.odometry import OdometryReading


@dataclass
class RobotObservation:
    """What one robot's drivers publish after a step (no ground truth except ``truths``)."""

    robot: str
    scans: tuple[Scan, ...]
    truths: tuple[ScanTruth, ...]
    mounts: tuple[Mount, ...]
    odometry: OdometryReading
    estimate: PoseEstimate | None = None     # the robot's published pose (GRT or EKF)

    @cached_property
    def _fused(self) -> tuple[Scan, ScanTruth]:
        return fuse_scans(list(self.scans), list(self.mounts), f"{self.robot}/base_link", list(self.truths))

    @property
    def fused(self) -> Scan:
        """The 360° scan in ``<robot>/base_link`` (720 bins at 0.5°)."""
        return self._fused[0]

    @property
    def fused_truth(self) -> ScanTruth:
        return self._fused[1]


class StepTimes:
    """Wall-clock seconds per phase of :meth:`World.step`, summed since the last
    :meth:`clear`: ``autopilot`` (the commands: checks and navigation), ``physics`` (the
    sub-steps), ``scans`` (ray casting), ``pose``
    (the pose source), ``hooks`` (the post-observation hooks) and ``step`` (all of it).
    Benchmarks read it; code around the world may :meth:`add` its own phases (the
    environments add ``observations``)."""

    def __init__(self):
        self.seconds: Counter = Counter()

    def add(self, phase: str, seconds: float) -> None:
        self.seconds[phase] += seconds

    def clear(self) -> None:
        self.seconds.clear()
