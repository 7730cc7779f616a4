mint: 1
	limits: {
