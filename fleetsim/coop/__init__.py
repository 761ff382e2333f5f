"""Cooperative localization on the simulator: scenarios, the detectors the fleet runs, the
runner that feeds their detections to the cooperative layer, and the scores of its runs."""

# ``fleetsim coop --detector`` kinds: the oracle (fleetsim.coop.oracle), and those that read each
# robot's scans (fleetsim.coop.detectors), of which the learned ones take weights.
SCAN_DETECTORS = ("learned", "cls", "geom")
DETECTORS = ("oracle", *SCAN_DETECTORS)
WEIGHTED_DETECTORS = ("learned", "cls")
