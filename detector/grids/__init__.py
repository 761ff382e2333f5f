"""The thesis' grid detectors (§4, §5): what they read and how they run and learn.

Inputs: the robot-centred grid and its pixel convention (:mod:`.robot_grid`), the thesis' input
maps — binary, ray-traced, accumulated, stacks, static-map crops (:mod:`.representations`) —
and the ray-tracing kernel (:mod:`.raytrace`). Running: the online detector of DYN-STACK,
DYN-LSTM, DYN-MAP, DIF, CLS and CLS-RAY (:mod:`.online`), the DYN-MAP gate in front of CLS
(:mod:`.preprocess`), hypotheses from the class heatmaps (:mod:`.extract`). Learning: the
stateful stream datasets (:mod:`.datasets`), the losses (:mod:`.losses`) and the trainer
(:mod:`.train`). The networks themselves are :mod:`fleetsim.detector.nets`.
"""
