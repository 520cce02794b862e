"""The craft of ch. II–IV: plenum, hull–wave contact, forces (the seal algebra once), trim, the linear model, parametric eigenvalues."""
