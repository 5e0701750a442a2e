# Trained by: gs-train --config models/spread_5x5_3/config.yaml --out models/spread_5x5_3
# The world: its scenario, size and reward constants.
scenario: spread
grid: 5
scouts: 3
items: 3
rewards:
  step: -1
  treat: 10
  remaining: -2
  collision: -2
  distance: -2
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
    lower_at: 0
    window: 50
    floor: 1
  recoverer:
    enabled: true
    history: 20
    valid_weight: 3
  coded:  # mode belief: V blocks of the paper's frame size
    cap: 10
    adapt: true
    floor: 1
    window: 8
    interleave: true
    tracking_frames: true
    beam: 32
    deviation: 0.05

# The channel the link runs over (bsc, gilbert_elliott or fading; p: the mean flip rate).
channel:
  model: bsc
  p: 0.1

# Seeds of the training episodes, the evaluation episodes and the channel's noise.
seeds:
  train: 1
  eval: 1
  noise: 1
  learners: one_way  # one_way: each DQN learner's seed, one way from train (a scout process may be given it)

# Training: the method (dqn | imitation); the DQN learner's episodes, network, optimiser and
# epsilon-greedy schedule; imitation's DAgger rounds and expert (exact | plan: big teams; it uses
# hidden, input_scale and max_steps too).
train:
  method: imitation
  imitation:
    rounds: 16
    episodes_per_round: 3000
    epochs: 2
    batch: 128
    lr: 0.001
    expert_mix: 0.2
    expert: exact
    joint: true  # one network for the team's joint action
    optimal_sets: true  # joint: fitted to every optimal joint action, not one
    symmetries: true  # optimal_sets: also each state's 7 rotated and mirrored images
  episodes: 150000
  max_steps: 60
  threads: 1
  hidden: [512, 512]
  lr: 0.001
  batch: 32
  gamma: 0.95
  tau: 0.01
  replay: 50000
  grad_clip: 100
  input_scale: 0.25
  reward_scale: 0.1
  epsilon:
    start: 0.9
    end: 0.01
    decay: 5000
