"""s3o_compile."""
