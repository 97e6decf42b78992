"""Floor 4, report: figure data from loaded results and the plotting of them (no physics)."""
