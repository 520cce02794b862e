"""Running the book: the notebook runner, sweeps, worker pools and the xr3 command line."""

import os as _os

#: One BLAS thread in every kernel and worker the pipeline starts (they inherit the environment), unless the caller
#: set it.  The studies' matrices are small (≤ 100 × 100): OpenBLAS's threads took the ride-control chapter from 12 to
#: 34 CPU-s alone, and with two studies at a time on two cores they fought for them (103 s of wall time in a main job).
for _name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    _os.environ.setdefault(_name, "1")

