"""The recording schema: the manifest's format tag and the arrays every shard holds.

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
