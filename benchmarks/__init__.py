"""Performance targets of s3o: one module `bench_<name>.py` per target, run through the one
harness (`benchmarks.harness`): `python -m benchmarks NAME [options]`, or all of them with
`python -m benchmarks` (`make bench`). Results go to `benchmarks/results/<name>.json`."""
