"""Where the system Chromium is, for the gallery's browser tests and its screenshot: the site
is checked in a real browser installed from the system packages, never one downloaded by a
test tool."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

BROWSERS = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")


def find_browser() -> str | None:
    """$S3O_CHROMIUM (None when that file does not exist), else the first of BROWSERS on PATH."""
    env = os.environ.get("S3O_CHROMIUM")
    if env:
        return env if Path(env).is_file() else None
    for name in BROWSERS:
        found = shutil.which(name)
        if found:
            return found
    return None
