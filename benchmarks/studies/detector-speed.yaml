# detector-speed (benchmarks/studies/detector_speed.py): the online detection pipeline on one core
# (thesis §6.1: 3-5 Hz on a 2-core notebook).
full:
  world: machine_room
  seed: 0
  scans: 100
  heatmaps: 50
  calls: 100
  repeats: 5
  model_repeats_fast: 20
  model_repeats_thesis: 5
  models: [dyn-stack, dyn-lstm, dyn-map, cls, cls-ray]
quick:
  scans: 30
  heatmaps: 10
  calls: 20
  repeats: 3
  model_repeats_fast: 5
  model_repeats_thesis: 2
