# The shipped FindingTreat model over a bit-erasure channel (system tests).
scenario: finding_treat
model: ../../../models/finding_treat
channel:
  model: erasure
  p: 0.4      # the erasure probability
