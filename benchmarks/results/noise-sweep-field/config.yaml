# noise-sweep under field errors: the published grid (benchmarks/studies/noise-sweep.yaml) with its localization
# columns only; the detector column runs the thesis protocol of its weights whatever the preset, so it is the
# default run's. fleetsim bench noise-sweep --config benchmarks/results/noise-sweep-field/config.yaml
#   --out benchmarks/results/noise-sweep-field
full:
  world: machine_room
  fleet: [raw, cob]
  seconds: 40.0
  seeds: 5
  odometry: [low, nominal, high, extreme]
  sensor_std_m: [0.005, 0.01, 0.02, 0.04]
  columns: [ekf, coop]
  extractor_knows_noise: true
  detector_models: [dyn-map, cls]
  coop_scenario: corridor
  coop_seconds: 62.0
  preset: field
