# noise-sweep (benchmarks/studies/noise_sweep.py): over odometry noise x range noise: EKF localization, the shipped
# detectors (precision / recall / position error) and the cooperative gain (CI vs none, oracle detector).
full:
  world: machine_room
  fleet: [raw, cob]
  seconds: 40.0
  seeds: 5
  odometry: [low, nominal, high, extreme]      # std x0.5, x1, x2, x4 of the nominal alpha model
  sensor_std_m: [0.005, 0.01, 0.02, 0.04]      # S300 default 0.01 m (thesis §6.2)
  columns: [ekf, detector, coop]
  extractor_knows_noise: true
  detector_models: [dyn-map, cls]              # shipped EKF weights, thesis protocol episodes (10 Hz)
  coop_scenario: corridor                      # fleetsim.coop.scenarios: robot A drifts in a feature-poor corridor
  coop_seconds: 62.0                           # the corridor run before A waited in view (it now lasts 78 s): kept so results stay comparable
  preset: default                              # the ekf and coop columns' simulator preset (--preset); field: with field errors
quick:
  seconds: 4.0
  seeds: 2
  odometry: [nominal, extreme]
  sensor_std_m: [0.01, 0.04]
  coop_seconds: 62.0                           # the gain shows once B sees A (after ~40 s)
