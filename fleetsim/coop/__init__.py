"""Cooperative localization on the simulator: scenarios, the detectors the fleet runs, the
runner that feeds their detections to the cooperative layer, and the scores of its runs."""
