# preprocessing (benchmarks/studies/preprocessing.py): the classifier with / without DYN-LSTM or DYN-MAP
# gating of its input, thesis Tables 6.16 / 6.17 (§6.10), on the same episodes.
full:
  world: warehouse
  localization: ekf
  seeds: [1000, 1001]
  minutes: 1.5
  classifiers: [cls, cls-ray]
  gates: [dyn-lstm, dyn-map]
quick:
  seeds: [1000]
  minutes: 0.05
  classifiers: [cls]
