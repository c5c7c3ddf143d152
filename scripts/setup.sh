#!/usr/bin/env bash
# Installs what vomcts needs on Debian bookworm (as root, or with sudo) and
# builds it into build/. Idempotent: installs only what is missing and
# rebuilds incrementally.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake pkg-config git
  libbox2d-dev        # physics: world, bodies, contacts
  libeigen3-dev       # geometry
  libosmesa6-dev      # off-screen OpenGL (software)
  libpng-dev          # PNG frames
  libgif-dev          # animated GIF replays
  libyaml-cpp-dev     # scenario files
  libcli11-dev        # command line
  libnlopt-cxx-dev    # NMPC solvers
  libstb-dev          # stb_easy_font for text in frames
  nlohmann-json3-dev  # records, sweep rows
  googletest libgtest-dev libbenchmark-dev
  gnuplot-nox         # sweep figures
  clang libclang-rt-14-dev  # libFuzzer and sanitizer runtimes
  dpkg-dev            # cpack -G DEB: dpkg-shlibdeps derives the Depends
  pybind11-dev python3-dev python3-numpy  # the vomcts Python package (python/)
  python3-pytest      # its tests (tests/python)
  python3-cloudpickle python3-typing-extensions  # what ../shared/third_party/gymnasium imports (its tests run in tests/python)
  python3-setuptools python3-pip python3-venv  # pip install --no-build-isolation . into a venv
  chromium chromium-driver python3-selenium  # the browser viewer's tests (tests/viewer): headless Chromium
)
# The viewer page's uPlot comes from npm (render/web/package-lock.json): Debian's
# nodejs and npm, unless the machine already has an npm (NodeSource's, say).
command -v npm >/dev/null 2>&1 || PACKAGES+=(nodejs npm)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# uPlot exactly as the lock file pins it, into render/web/node_modules (the
# build inlines it into the viewer page); again only when the lock file changed.
if [ ! -f render/web/node_modules/.package-lock.json ] ||
   [ render/web/package-lock.json -nt render/web/node_modules/.package-lock.json ]; then
  (cd render/web && npm ci --ignore-scripts --no-audit --no-fund --prefer-offline >/dev/null)
fi

BUILD_DIR=${VOMCTS_BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release ${VOMCTS_CMAKE_ARGS:-} >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)"
