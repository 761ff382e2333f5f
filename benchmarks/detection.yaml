# detection (benchmarks/detection.py): the shipped detectors beside the thesis' simulation rows.
full:
  seeds: [1000, 1001]       # never used in training
  minutes: 1.5              # per seed, 10 Hz: 900 frames
quick:
  seeds: [1000]
  minutes: 0.2
