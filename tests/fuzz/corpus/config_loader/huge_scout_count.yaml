scenario: spread
grid: 4
scouts: 000000000000001925408088
