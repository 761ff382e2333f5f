# generalization (benchmarks/studies/generalization.py): dynamic detectors over MR, STC-OBJ, WH, DYN-OBJ,
# STC-ROB (thesis Tables 6.3 / 6.4, GRT).
full:
  localization: grt
  seeds: [1001]             # never used in training
  minutes: 1.0
  models: [dyn-lstm, dyn-map, dif]
  variants: [MR, MR+STC-OBJ, WH, MR+DYN-OBJ, MR+STC-ROB]
quick:
  minutes: 0.2
