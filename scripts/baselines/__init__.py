"""Brute-force baselines for scripts/bench.py: what a Python user would write first."""
