"""Sweeps: a grid or a random sample of a benchmark scenario's parameters, gait options and
seeds, run on the package's Dask engine, each job's result stored as it finishes."""
