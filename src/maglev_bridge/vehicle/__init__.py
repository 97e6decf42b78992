"""Floor 1, the vehicle: the 5-module EMS train (eqs. 1-2), the magnet law (eq. 6) and the gap
controller with its state observer (eqs. 3-5), as compiled functions the coupled loop calls."""
