"""Command-line front ends of the compile layer (`s3o-compile`, `s3o scene`, `s3o solve`, `s3o bench`)."""
