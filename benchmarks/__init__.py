"""Performance targets of s3o: one module `bench_<name>.py` per target, each with `main(argv) -> int`
(0 when every target is met). Run them all with `python -m benchmarks`, or some by name:
`python -m benchmarks maps`. Results go to `benchmarks/results/<name>.json`."""
