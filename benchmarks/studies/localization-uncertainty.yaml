# localization-uncertainty (benchmarks/studies/localization_uncertainty.py): GRT- vs EKF-trained detectors
# on GRT and EKF localization, thesis Tables 6.6-6.9 (simulated rows).
full:
  seeds: [1000, 1001]          # never used in training (the evaluation refuses training pairs)
  minutes: 1.5                 # per seed, 10 Hz: 900 frames
  models: [dyn-lstm, dyn-map, dif, cls, cls-ray]
  worlds: [machine_room, warehouse]
  preset: thesis               # the episodes' simulator preset (--preset); thesis-field: with field errors, 10 Hz
quick:
  seeds: [1000]
  minutes: 0.05
  models: [dyn-map, dif, cls]
  worlds: [machine_room]
