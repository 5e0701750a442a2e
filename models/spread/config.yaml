# Trained by: gs-train --config models/spread/config.yaml --out models/spread
# The world: its scenario, size and reward constants.
scenario: spread
grid: 3
scouts: 2
items: 2
rewards:
  step: -1
  treat: 10
  remaining: -2
  collision: -2
  distance: -10
  done: 100

# The link: the frame's check, the copies V of each frame, the message recoverer.
link:
  check: crc8
  copies: adaptive
  adaptive:
    start: 5
    step: 2
    cap: 10
    min_frames: 3
    threshold: 0.3
  recoverer:
    enabled: true
    history: 20
    valid_weight: 3
  coded:  # mode belief: V blocks of the paper's frame size per step (docs/PROTOCOL.md)
    cap: 10
    adapt: true
    floor: 1
    window: 8
    interleave: true
    tracking_frames: true
    beam: 32
    deviation: 0.05

# The channel the link runs over (bsc: every bit flips with probability p).
channel:
  model: bsc
  p: 0.1

# Seeds of the training episodes, the evaluation episodes and the channel's noise.
seeds:
  train: 1
  eval: 1
  noise: 1
  learners: invertible  # as these weights were trained (before one_way existed); not for training over DDS

# The DQN learner: episodes, network, optimiser and the epsilon-greedy schedule.
train:
  episodes: 150000
  max_steps: 200
  threads: 1
  hidden: [256, 128, 128]
  lr: 5e-04
  batch: 64
  gamma: 0.99
  tau: 0.01
  replay: 50000
  grad_clip: 100
  input_scale: 0.5
  reward_scale: 0.1
  epsilon:
    start: 0.9
    end: 0.01
    decay: 8000
