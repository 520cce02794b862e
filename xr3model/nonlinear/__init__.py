"""The seal-gapping non-linearity (ch. V.E, VII): describing functions, harmonic balance, the non-linear model in regular waves beside its predictions."""
