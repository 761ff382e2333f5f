"""Messages that cross from the detector to the cooperative layer.

:class:`RelativeDetection` is one hypothesis "a robot of class ``cls`` is at ``xy`` in my
frame": it is what :mod:`fleetsim.detector.grids.extract` returns and what ``fleetsim.localization.cooperative``
consumes, and it travels over ROS as ``geometry_msgs/PoseWithCovarianceStamped``. It lives
in the bottom layer, which both import.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, eq=False)
class RelativeDetection:
    """A detected robot, relative to the observer.

    Parameters
    ----------
    cls : robot class name (e.g. ``"cob"``, ``"raw"``).
    xy : (2,) position of the detected robot's centre in the observer's base frame
        (``<observer>/base_link``, x forward, y left), metres.
    covariance : (2, 2) position covariance, m².
    confidence : score in [0, 1] (e.g. the mean class probability of the cluster).
    stamp : time of the scan the hypothesis came from, s.
    observer : name of the observing robot (e.g. ``"cob_0"``); empty when unknown.
    frame_id : the frame of ``xy`` (defaults to ``<observer>/base_link``).
    heading : the detected robot's heading in that frame (rad), where the detector estimates
        it; for a footprint that a half turn maps onto itself (a rectangle) it is known
        only modulo pi. None: not estimated.

    Construction never validates: hypotheses from a detector or a bag may be malformed,
    and the cooperative layer rejects and counts them. :meth:`problem` says what is wrong.
    """

    cls: str
    xy: np.ndarray
    covariance: np.ndarray
    confidence: float = 1.0
    stamp: float = 0.0
    observer: str = ""
    frame_id: str = ""
    heading: float | None = None

    def __post_init__(self):
        object.__setattr__(self, "xy", np.asarray(self.xy, np.float64))
        object.__setattr__(self, "covariance", np.asarray(self.covariance, np.float64))
        if not self.frame_id and self.observer:
            object.__setattr__(self, "frame_id", f"{self.observer}/base_link")

    def problem(self) -> str | None:
        """Why this hypothesis must not be fused (``None`` if it is well formed)."""
        if self.xy.shape != (2,):
            return f"xy must have shape (2,), got {self.xy.shape}"
        if self.covariance.shape != (2, 2):
            return f"covariance must have shape (2, 2), got {self.covariance.shape}"
        if not (np.all(np.isfinite(self.xy)) and np.all(np.isfinite(self.covariance))):
            return "non-finite position or covariance"
        if not np.allclose(self.covariance, self.covariance.T, atol=1e-12):
            return "covariance is not symmetric"
        if np.linalg.eigvalsh(self.covariance)[0] <= 0:
            return "covariance is not positive definite"
        if not (np.isfinite(self.confidence) and 0.0 <= self.confidence <= 1.0):
            return f"confidence must be in [0, 1], got {self.confidence!r}"
        if self.heading is not None and not np.isfinite(self.heading):
            return f"heading must be finite or None, got {self.heading!r}"
        return None
