name: mini
links: [base, {name: arm
	stature: 1
