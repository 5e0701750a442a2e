scenario: finding_treat
channel:
  model: fading
  p: 0.2
  depth: 0.15
  period: 32
