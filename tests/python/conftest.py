"""Shared paths for the Python tests: the checkout, the CLI binary and the
package (PYTHONPATH=build/python, set by ctest)."""
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("VOMCTS_BUILD_DIR", ROOT / "build"))
CLI = pathlib.Path(os.environ.get("VOMCTS_BINARY", BUILD / "tools" / "vomcts"))
PAPER = ROOT / "scenarios" / "paper.yaml"


def run_cli(*args, check=True):
    return subprocess.run([str(CLI), *map(str, args)], capture_output=True, text=True, check=check,
                          cwd=ROOT)


@pytest.fixture
def paper():
    return str(PAPER)
