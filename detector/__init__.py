"""detector: the thesis' LIDAR robot detectors and the grids they read (thesis §4, §5).

``detector.gridmap`` turns scans and poses into the thesis' input representations
(binary, ray-traced and accumulated grid maps, stacked 1-D scans, static-map crops).
``detector.extract`` turns heatmaps into calibrated ``RelativeDetection`` hypotheses,
``detector.geom`` is the classical footprint-fit baseline, ``detector.metrics`` scores both.
The package consumes plain arrays and the message types of ``localization.scan``; it
never imports ``fleetsim``, so it also runs on real recorded scans (docs/design.md). Modules
that need torch import it themselves; importing ``detector`` stays light.
"""
