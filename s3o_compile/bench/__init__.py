"""Solver-benchmark suites (generated domains) and the zero-setup runner behind `s3o bench`."""
