"""The contract every layer of fleetsim shares: message types, pose math, the occupancy map,
the fused-scan layout, the robot catalogue, the recording schema, the detector protocol, the
thesis' reference figures and the usage error.

Its modules import nothing else of fleetsim (numpy and the standard library only), so the
worlds, localization, detector and simulator layers all import downward from here.
"""
