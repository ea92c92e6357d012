"""Where the repository is, for tests that read its documents and committed files."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
