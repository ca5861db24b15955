"""Test-suite settings shared by every test module."""

from __future__ import annotations

import os

import pytest


@pytest.fixture(autouse=True, scope="session")
def private_s3o_cache(tmp_path_factory: pytest.TempPathFactory) -> None:
    """The suite's caches (robot envelopes, reachability maps, self-collision pairs) go to a
    temporary folder, never the user's ~/.cache/s3o: a test run must not change what later
    commands read. Child processes inherit it; a test may still point S3O_CACHE elsewhere."""
    if "S3O_CACHE" not in os.environ:
        os.environ["S3O_CACHE"] = str(tmp_path_factory.mktemp("s3o-cache"))
