"""Floor 2, train-bridge interaction: Newmark-beta, the coupled loop (eq. 9) and its kernel, the
run of one case, linear stability, guideway irregularity and the time-step and memory guards."""
