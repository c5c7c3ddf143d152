"""Builds the vomcts extension with the project's CMake build (the same
sources and flags as build/python) for the interpreter running pip, then
packages python/vomcts with it. VOMCTS_PIP_BUILD_DIR picks the CMake build
folder (default build/pip, kept between installs so rebuilds are incremental)."""
import os
import shutil
import subprocess
import sys

from setuptools import Distribution, setup
from setuptools.command.build_py import build_py

ROOT = os.path.dirname(os.path.abspath(__file__))


class CMakeBuildPy(build_py):
    def run(self):
        super().run()
        build_dir = os.environ.get("VOMCTS_PIP_BUILD_DIR", os.path.join(ROOT, "build", "pip"))
        args = os.environ.get("VOMCTS_CMAKE_ARGS", "").split()
        subprocess.check_call(["cmake", "-S", ROOT, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
                               "-DVOMCTS_PYTHON=ON",
                               # a venv's python is a link to its base interpreter, whose ABI and
                               # NumPy headers the extension is built for
                               f"-DPython_EXECUTABLE={os.path.realpath(sys.executable)}", *args])
        subprocess.check_call(["cmake", "--build", build_dir, "--target", "vomcts_python",
                               f"-j{os.cpu_count() or 1}"])
        built = os.path.join(build_dir, "python", "vomcts")
        target = os.path.join(self.build_lib, "vomcts")
        for name in os.listdir(built):
            if name.startswith("_core") and name.endswith(".so"):
                shutil.copy2(os.path.join(built, name), os.path.join(target, name))


class BinaryDistribution(Distribution):
    def has_ext_modules(self):
        return True


setup(cmdclass={"build_py": CMakeBuildPy}, distclass=BinaryDistribution)
