"""Scoring the detectors (thesis §6.4 and the DR-SPAAM convention): :mod:`.matching` pairs
hypotheses with the truth, :mod:`.metrics` accumulates precision, recall, position error, AP
and peak F1 over frames and pools episodes."""
