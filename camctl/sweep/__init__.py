"""Max-force search and sweeps over config grids."""
