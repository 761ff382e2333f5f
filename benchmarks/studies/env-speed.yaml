# env-speed (benchmarks/studies/env_speed.py): PettingZoo parallel-env steps per second.
full:
  world: warehouse
  fleet: [cob, raw, cob, raw, agv]
  steps: 300        # timed steps per repeat, after 5 warm-up steps
  repeats: 5
  seed: 0
  irsim_steps: 20   # IR-SIM cell (benchmarks/studies/irsim_baseline.py): ~0.5 s a step here, so fewer
  irsim_repeats: 3
  probe_scans: 60   # the VM speed probe: sim-speed's pymunk loop, machine_room
quick:
  steps: 40
  repeats: 3
  irsim_steps: 5
  irsim_repeats: 3
  probe_scans: 10
targets:             # summary key -> the figure this study sets out to reach
  steps_per_s: ">= 300"
