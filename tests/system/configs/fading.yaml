# The shipped FindingTreat model over a slowly fading channel (system tests).
scenario: finding_treat
model: ../../../models/finding_treat
channel:
  model: fading
  p: 0.2       # the mean flip rate
  depth: 0.1   # p swings between 0.1 and 0.3
  period: 16   # steps per fade cycle
