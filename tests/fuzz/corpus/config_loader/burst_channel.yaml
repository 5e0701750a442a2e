scenario: spread
channel:
  model: gilbert_elliott
  p: 0.3
  burst: 12.5
