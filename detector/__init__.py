"""fleetsim.detector: the LIDAR robot detectors, one subpackage or module per family (thesis §4, §5).

- ``fleetsim.detector.grids`` — the thesis' grid detectors: input grids, the online detector of
  DYN-STACK, DYN-LSTM, DYN-MAP, DIF, CLS and CLS-RAY, extraction, training;
  ``fleetsim.detector.nets`` — their networks (and CLS-POINTS').
- ``fleetsim.detector.points`` — CLS-POINTS, the scan-point detector (ours).
- ``fleetsim.detector.geom`` — the classical footprint-fit baseline.
- ``fleetsim.detector.evaluation`` — matching and metrics.
- Shared by them: the model names (``model_kinds``), labels, footprints, the sample featurizer,
  network inputs, covariance calibration, the free-space check, class tracking, recordings,
  weights files.

Every detector implements ``fleetsim.core.detector.Detector``. The package consumes plain arrays
and the message types of ``fleetsim.core``; of the simulator it imports nothing
(docs/design.md), so it also runs on real recorded scans. Modules that need torch import it
themselves; importing ``fleetsim.detector`` stays light.
"""
