"""The recording schema: the manifest's format tag, the arrays every shard holds, the ego's
localization modes and scanner modes, the thesis' dataset variants, and the pose sources a
simulated robot may run on.

``fleetsim record`` writes a directory of ``manifest.json`` (``format`` :data:`FORMAT`) and
compressed shards; each shard holds, per sample, the arrays of :data:`SAMPLE_KEYS` and, for
a fused recording, those of :data:`FUSED_KEYS`. The writer (``fleetsim.data.record``), the
reader (``fleetsim.detector.recording``) and the bag exporter (``fleetsim.ros.runlog``) all
read them here.
"""
from __future__ import annotations

FORMAT = "fleetsim-recording/1"
# Every shard: the step's time, per scanner its ranges and truth, the ego's true and
# estimated pose with covariance, its odometry increment, and every mover's true pose.
SAMPLE_KEYS = ("t", "scans", "hit_kind", "hit_object", "pose_true", "pose_est", "pose_cov", "odometry",
               "mover_poses")
# A fused recording also: the fused 360° scan and its truth.
FUSED_KEYS = ("fused", "fused_kind", "fused_object")

# The ego's pose source in training and evaluation data: true (grt) or EKF-estimated poses.
LOCALIZATION_MODES = ("grt", "ekf")
# Every pose source a simulated robot may run on (``fleetsim.sim.localizer``): those, and dead reckoning.
POSE_SOURCES = (*LOCALIZATION_MODES, "dead-reckoning")
# The ego's scanners in a recording: the fused 360° scan, or one S300 on a standing ego (DYN-STACK data).
SCANNER_MODES = ("fused", "static-270")
# The thesis' dataset variants (§6.4); the episode of each is ``fleetsim.data.record.VARIANTS``.
VARIANT_NAMES = ("MR", "MR+STC-OBJ", "MR+STC-ROB", "MR+DYN-OBJ", "WH")
