"""Where the project's files are: the studies, the book, the executed chapters and the results.

``XR3_ROOT`` points the package at another checkout; ``XR3_RESULTS`` and ``XR3_CHAPTERS`` move the
default results folder and the executed chapters (a test reruns a dataset's command in a scratch
folder with them).
"""

from __future__ import annotations

import os
from pathlib import Path

#: The installed package's own folder and the checkout it sits in (its source, its lock, its git history).
PACKAGE_DIR = Path(__file__).resolve().parent
SOURCE_ROOT = PACKAGE_DIR.parent
LOCK = SOURCE_ROOT / "environment-lock.txt"
ROOT = Path(os.environ.get("XR3_ROOT", SOURCE_ROOT))
STUDIES = ROOT / "studies"
BOOK = ROOT / "book"
CHAPTERS = Path(os.environ.get("XR3_CHAPTERS", BOOK / "chapters"))
RESULTS = Path(os.environ.get("XR3_RESULTS", ROOT / "results"))
