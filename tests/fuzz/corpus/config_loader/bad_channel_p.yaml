# A bit-flip probability above one half: the loader must name this file and line.
scenario: finding_treat
channel:
  model: bsc
  p: 0.75
