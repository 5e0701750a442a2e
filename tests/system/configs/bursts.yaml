# The shipped FindingTreat model over a Gilbert-Elliott burst channel (system tests).
scenario: finding_treat
model: ../../../models/finding_treat
channel:
  model: gilbert_elliott
  p: 0.3      # the mean flip rate
  burst: 16   # mean bad spell, in bits
