"""Running the book: the notebook runner, sweeps, worker pools and the xr3 command line."""
