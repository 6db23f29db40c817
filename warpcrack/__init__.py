"""warpcrack: crack propagation in viscoelastic spring-bead lattices."""

__version__ = "0.1.0"
