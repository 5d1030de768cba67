limits:
	nope: 1
