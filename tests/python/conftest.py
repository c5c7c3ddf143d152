"""Shared paths for the Python tests: the checkout, the CLI binary and the
package (PYTHONPATH=build/python, set by ctest), and Gymnasium 1.4.0 from
../shared/third_party/gymnasium beside the checkout (pure Python) when it is
there, put first on sys.path before vomcts is imported."""
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
GYMNASIUM_DIR = ROOT.parent / "shared" / "third_party" / "gymnasium"
if (GYMNASIUM_DIR / "gymnasium" / "__init__.py").is_file():
    sys.path.insert(0, str(GYMNASIUM_DIR))
    # spawned workers (AsyncVectorEnv, context="spawn") see it too
    os.environ["PYTHONPATH"] = os.pathsep.join(filter(None, [str(GYMNASIUM_DIR), os.environ.get("PYTHONPATH")]))
SCENARIOS = sorted((ROOT / "scenarios").glob("*.yaml"))
BUILD = pathlib.Path(os.environ.get("VOMCTS_BUILD_DIR", ROOT / "build"))
CLI = pathlib.Path(os.environ.get("VOMCTS_BINARY", BUILD / "tools" / "vomcts"))
PAPER = ROOT / "scenarios" / "paper.yaml"


def run_cli(*args, check=True):
    return subprocess.run([str(CLI), *map(str, args)], capture_output=True, text=True, check=check,
                          cwd=ROOT)


@pytest.fixture
def paper():
    return str(PAPER)
