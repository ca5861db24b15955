"""s3o_ground."""
