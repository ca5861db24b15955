"""s3o_exec."""
