"""fleetsim.detector: the thesis' LIDAR robot detectors and the grids they read (thesis §4, §5).

``fleetsim.detector.grids.representations`` turns scans and poses into the thesis' input representations
(binary, ray-traced and accumulated grid maps, stacked 1-D scans, static-map crops).
``fleetsim.detector.extract`` turns heatmaps into calibrated ``RelativeDetection`` hypotheses,
``fleetsim.detector.geom`` is the classical footprint-fit baseline, ``fleetsim.detector.metrics`` scores both.
The package consumes plain arrays and the message types of ``fleetsim.core``; of the
simulator it imports nothing (docs/design.md), so it also runs on real recorded scans (docs/design.md). Modules
that need torch import it themselves; importing ``fleetsim.detector`` stays light.
"""
