"""The simulator: a pybullet world of a house (`world`), its egocentric camera (`camera`, drawn
by pybullet or the `raster` renderer) and the paper's agent (`agent`)."""
