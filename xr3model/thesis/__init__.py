"""The thesis as evidence: its published statements with their sources, its figures, its grids, the tolerance classes, the readings of the source and the checks per chapter."""
