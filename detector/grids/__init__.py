"""The grid representations the detectors read: the robot-centred grid and its pixel
convention, the thesis' input maps (binary, ray-traced, accumulated, stacks, static-map
crops) and the ray-tracing kernel."""
