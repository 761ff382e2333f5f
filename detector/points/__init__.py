"""CLS-POINTS, the scan-point detector (ours, not in the thesis): a network classifies each return
of the fused scan and votes for robot centres, footprint fits settle the class.

:mod:`.features` — the per-return inputs (range, neighbours, the map channel) and the votes out;
:mod:`.detector` — :class:`~fleetsim.detector.points.detector.PointsDetector`, as a robot runs it;
:mod:`.train` — training on endless generated rooms. The network is
:mod:`fleetsim.detector.nets.points`.
"""
