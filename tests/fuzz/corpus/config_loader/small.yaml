scenario: spread
link: {copies: 3}
