# soak (benchmarks/studies/soak.py): RSS over one long parallel-env episode.
full:
  world: warehouse
  fleet: [cob, raw]
  localization: ekf
  steps: 500000        # measured steps, after the warm-up
  warmup_steps: 2000
  samples: 20          # RSS readings after the first, evenly spaced
  seed: 0
quick:
  steps: 100000        # still >= 100k: the quick suite (bench all --quick) leaves the study out
  samples: 10
