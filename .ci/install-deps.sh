#!/usr/bin/env bash
# Installs what pitchlab needs on Debian 12 (as root). Idempotent: packages already
# present are skipped by apt, and apt's lists are refreshed only when a package is
# missing; `npm ci` for the viewer's browser test runs only when tests/viewer/node_modules
# is missing or package-lock.json changed since it last ran.
#
#   bash .ci/install-deps.sh          everything: the build, the whole test suite (format
#                                     check, Python, MPI, the browser and clip tests)
#   bash .ci/install-deps.sh --main   only what building `pitchlab` and running a config
#                                     need (the README's main job): the libraries, the
#                                     compilers, rsvg-convert for the plots' PNGs; no
#                                     browser, video tools, Node.js, Python or MPI
#   ... --list                        print the packages the mode needs, install nothing
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
mode=all
list=false
for arg in "$@"; do
  case "$arg" in
    --main) mode=main ;;
    --list) list=true ;;
    *)
      echo "install-deps: unknown option '$arg' (allowed: --main, --list)" >&2
      exit 2
      ;;
  esac
done

# What `cmake --preset release && cmake --build --preset release --target pitchlab`
# needs (CMake configures the tests too, so GoogleTest and Google Benchmark are here),
# and what a run uses.
main_packages=(
  build-essential cmake ninja-build git
  libbox2d-dev libeigen3-dev libnlopt-cxx-dev libtbb-dev
  nlohmann-json3-dev libcli11-dev libfmt-dev libtomlplusplus-dev
  # zlib: compressed game streams (games.jsonl.gz, experiments/run/stream/).
  zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # rsvg-convert: the PNG beside every SVG plot of a run (experiments/report/png_export.h).
  librsvg2-bin
)
# The rest of the test suite.
test_packages=(
  # The format check (ctest format_check: every C and C++ file as .clang-format says).
  clang-format
  # The Python module (python/) and its tests: for Debian's /usr/bin/python3.
  python3-dev python3-pybind11 pybind11-dev python3-numpy python3-pytest python3-pandas
  # MPI: `mpirun -np N pitchlab ...` across ranks (experiments/run/mpi/).
  libopenmpi-dev openmpi-bin
  # The replay viewer's browser test (tests/viewer): headless chromium.
  chromium
  # ffmpeg (and its ffprobe): `pitchlab view REPLAY --mp4/--gif` clips
  # (viewer/clip_export.h) and their end-to-end test.
  ffmpeg
)
packages=("${main_packages[@]}")
if [ "$mode" = all ]; then
  packages+=("${test_packages[@]}")
  # Node.js and npm for the browser test. A machine may already have a Node.js of its
  # own (e.g. NodeSource's, which bundles npm and conflicts with Debian's npm package):
  # install Debian's only when the command is missing.
  command -v node >/dev/null 2>&1 || packages+=(nodejs)
  command -v npm >/dev/null 2>&1 || packages+=(npm)
fi
if [ "$list" = true ]; then
  printf '%s\n' "${packages[@]}"
  exit 0
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "install-deps: all packages present ($mode)" >&2
fi
[ "$mode" = all ] || exit 0

# playwright-core for tests/viewer, exactly as locked. Browsers are never downloaded:
# the test drives /usr/bin/chromium. The lock file's hash, stored in node_modules after
# a successful `npm ci`, tells whether it must run again.
viewer="$root/tests/viewer"
if [ -f "$viewer/package-lock.json" ]; then
  stamp="$viewer/node_modules/.pitchlab-lock.sha256"
  want="$(sha256sum "$viewer/package-lock.json" | cut -d' ' -f1)"
  if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
    echo "install-deps: npm ci in tests/viewer" >&2
    (cd "$viewer" && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund)
    echo "$want" >"$stamp"
  else
    echo "install-deps: tests/viewer/node_modules up to date" >&2
  fi
fi
