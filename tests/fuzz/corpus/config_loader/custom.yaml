# A valid config that changes every section from its defaults.
scenario: spread
grid: 4
scouts: 3
items: 3
rewards: {done: 50, distance: -2.5}
link:
  check: checksum
  copies: 7
  recoverer: {enabled: false}
channel: {model: bsc, p: 0.25}
seeds: {train: 18446744073709551615, eval: 2, noise: 3}
