"""maglev-bridge: vertical interaction of an LMS maglev train with the F-rail track and bridge.

Conventions (stated once): SI units in code and files (m, s, kg, N, Pa, A, rad; frequencies in
Hz where named ``freq``); x along the span in the running direction, y across, z up; arrays
have time on the last axis and modes on the last axis of mode-shape arrays.

Importing the package before numpy makes BLAS single-threaded unless the caller chose
otherwise (``OPENBLAS_NUM_THREADS`` etc.): the matrices here are small, and an idle OpenBLAS
pool busy-waits on a core that a second job or sample batch needs (README "Speed").
"""

import os as _os
import sys as _sys

if "numpy" not in _sys.modules:
    for _threads in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        _os.environ.setdefault(_threads, "1")

__version__ = "0.1.0"
