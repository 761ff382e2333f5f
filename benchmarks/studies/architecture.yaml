# architecture (benchmarks/studies/architecture.py): thesis Tables 6.1/6.2 ablations of our fast preset,
# each trained from scratch on a short schedule, evaluated on fresh seeds (360 SIM-MR GRT).
full:
  variants: [dyn-lstm/GRT, dyn-lstm/No Accumulated Input, dyn-lstm/1 ConvLSTM Layer, dyn-lstm/3 ConvLSTM Layers,
             dyn-lstm/Only Conv Layers, dyn-lstm/Conv & ConvLSTM Layers,
             cls/GRT, cls/No Weights, cls/Accumulated Input, cls/Only Conv Layers, cls/Only ConvLSTM Layers,
             cls/Last Layer 3x3, cls/All Layers 5x5]
  epochs: 3                  # 3 x 2 x 500 = 3,000 samples: <= 10 min per variant on this 2-core CPU
  phase1_epochs: 1           # CLS: 1 robot-only epoch first (thesis §5.4: 50 of 100)
  streams: 2
  samples_per_stream: 500
  window: 10
  train_seed: 0
  world: machine_room
  localization: grt
  eval_seeds: [2000, 2001]   # never trained on: training uses generated rooms
  eval_minutes: 1.0
quick:
  epochs: 1
  phase1_epochs: 0
  streams: 1
  samples_per_stream: 20
  eval_seeds: [2000]
  eval_minutes: 0.05
