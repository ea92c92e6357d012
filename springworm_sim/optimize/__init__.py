"""Gait optimisation: CMA-ES over a gait's options and the parameters that shape it."""
