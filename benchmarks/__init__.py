"""Side-by-side benchmarks of symrv against the baselines a user would otherwise use."""
