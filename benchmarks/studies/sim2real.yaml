# sim2real (benchmarks/studies/sim2real.py): thesis Tables 6.10-6.14 with the realism profile standing in for real data:
# the shipped simulation model, NEW (from scratch) and CTD (shipped, fine-tuned), both on a short schedule.
full:
  models: [dyn-stack, dyn-lstm, dyn-map, cls, cls-ray]
  variants: [shipped, NEW, CTD]
  epochs: 3                  # 3 x 2 x 500 = 3,000 samples of thesis-realistic rooms: <= 10 min per model here
  phase1_epochs: 1           # CLS: 1 robot-only epoch first
  streams: 2
  samples_per_stream: 500
  window: 10
  train_seed: 0
  ctd_lr: 1.0e-4             # fine-tuning at the thesis' Adam rate (Tables 4.1/5.1); NEW: the fast preset's 1e-3
  evals: ["warehouse:thesis", "warehouse:thesis-realistic", "machine_room:thesis-realistic"]
  eval_seeds: [2100, 2101]
  eval_minutes: 1.0
quick:
  models: [dyn-map, cls]
  epochs: 1
  phase1_epochs: 0
  streams: 1
  samples_per_stream: 20
  evals: ["warehouse:thesis", "warehouse:thesis-realistic"]
  eval_seeds: [2100]
  eval_minutes: 0.05
