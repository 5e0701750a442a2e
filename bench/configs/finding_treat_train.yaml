# The training benchmark (bench/train_dds_bench.py): the shipped FindingTreat model's config (the report's
# 100,000-episode run and hyper-parameters), with the learners' seeds one way, as training over DDS needs.
scenario: finding_treat  # finding_treat | spread; picks the defaults of grid, scouts and items

grid: 5    # K: the grid is K x K cells
scouts: 2  # M: scouts steered by the guide's messages
items: 2   # T: treats on the grid

rewards:
  step: -1         # every step
  treat: 10        # per treat eaten this step
  remaining: -2    # per treat still on the grid
  collision: -2    # Spread only: per blocked scout move this step
  distance: -10.0  # Spread only: times the summed distance to the nearest goal, truncated
  done: 100        # Spread only: when every goal is held

link:
  check: crc8       # crc8 | checksum | none: the 8-bit check appended to each frame
  copies: adaptive  # "adaptive" (grow V from adaptive.start) or a fixed V in [1, 63]
  adaptive:
    start: 5         # V at the start of a run, in [1, 63]
    step: 2          # V grows by this much when frames fail too often (>= 1)
    cap: 10          # V never grows past this, in [start, 63]
    min_frames: 3    # voted frames counted before failures are judged (>= 1)
    threshold: 0.3   # V grows once failures / frames reaches this, in (0, 1]
  recoverer:
    enabled: true    # repair a message whose check failed before acting on it
    history: 20      # H: steps remembered for recall (>= 1)
    valid_weight: 3  # C: anchor weight of a message whose check passed (>= 1)
  coded:             # mode belief: V blocks of the paper's frame size per step
    cap: 10          # blocks while any scout syncs: the paper's whole budget, in [1, 10]
    adapt: true      # while the team tracks, shrink V after calm frames and grow it back
    floor: 1         # the fewest blocks while tracking, in [1, cap]
    window: 8        # tracking frames judged together before V shrinks by one (>= 1)
    interleave: true # spread neighbouring coded bits apart on the channel
    tracking_frames: true  # once every scout is locked, frames carry the scouts' cells only
    beam: 32         # hypotheses a scout keeps while tracking (>= 1)
    deviation: 0.05  # prior probability that a peer leaves its network's action, in (0, 1)

channel:
  model: bsc  # bsc (every bit flips independently), gilbert_elliott (burst: mean bad spell in bits),
              # fading (depth, period: p drifts by +-depth over period steps), erasure (bits lost, marked)
  p: 0.1      # the mean bit-flip probability (erasure: the erasure probability), in [0, 0.5]

seeds:
  train: 1  # training episodes' worlds (unsigned 64-bit)
  eval: 1   # evaluation episodes' worlds, a stream apart from training's
  noise: 1  # the channel's bit flips
  learners: one_way

train:
  episodes: 100000   # the report's FindingTreat run
  max_steps: 500     # a training episode ends here even unsolved
  threads: 1         # see docs/TRAINING.md: Debian's OpenBLAS is not re-entrant
  hidden: [128, 128] # the report's network: 10 -> 128 -> 128 -> 5
  lr: 0.001          # Adam step size (the report's best: 1e-3)
  batch: 32          # the report's best
  gamma: 0.99
  tau: 0.005         # the report's best
  replay: 50000
  grad_clip: 100
  input_scale: 0.25  # coordinates / (K - 1) while training; folded into the saved weights
  epsilon:
    start: 0.9
    end: 0.05
    decay: 16000     # the report's best lambda
