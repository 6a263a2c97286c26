"""Where the repository's shared data lives."""

from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parent.parent
SHADERS_DIR = REPO_ROOT / "shaders"
SCENES_DIR = REPO_ROOT / "scenes"
GOLDEN_DIR = REPO_ROOT / "tests" / "golden"
BENCHMARK_DIR = REPO_ROOT / "benchmark"  # the committed results of `python -m py_reference bench`
