mint: 2
