#!/usr/bin/env bash
# gspm's one set-up script (the README's two commands, and the one package list):
#   ./setup.sh render   install what is missing, build, render scenes/cornell-box.json
#   ./setup.sh test     install what is missing (and chromium), build, run the whole test suite (ctest)
#   ./setup.sh packages print the Debian packages it installs, one a line (nothing else;
#                       .ci/check-packages reads the list from here)
# Idempotent: packages already installed are not touched; the build is incremental.
set -euo pipefail
cd "$(dirname "$0")"

mode="${1:-render}"
case "$mode" in render|test|packages) ;; *) echo "usage: $0 render|test|packages" >&2; exit 2;; esac

# openimageio-tools: Debian's OpenImageIO CMake config checks that its programs
# (/usr/bin/iconvert, oiiotool, ...) exist, and libopenimageio-dev does not
# depend on it. .ci/check-packages catches the next such miss.
# fonts-dejavu-core: the numbers on gspm diff's colour bar (OIIO's render_text).
# libassimp-dev: PLY and glTF 2.0 meshes (docs/scene-format.md says why Assimp).
# python3-matplotlib: gspm sweep's plot (verify/plot_sweep.py, run with /usr/bin/python3
# at run time; .ci/check-packages sees only what the build reads, so it cannot check this).
packages=(g++ cmake ninja-build libembree-dev libglm-dev libnanoflann-dev libopenimageio-dev
          openimageio-tools libtbb-dev nlohmann-json3-dev libtinyobjloader-dev libassimp-dev
          libcli11-dev libgtest-dev libbenchmark-dev fonts-dejavu-core python3-matplotlib)
# chromium (test only): SweepCommand.PageRendersInHeadlessChromium screenshots the
# sweep's page headless; without it that test skips.
test_packages=(chromium)
if [ "$mode" = packages ]; then
  printf '%s\n' "${packages[@]}" "${test_packages[@]}"
  exit 0
fi
wanted=("${packages[@]}")
[ "$mode" = test ] && wanted+=("${test_packages[@]}")
missing=()
for p in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  as_root=""
  [ "$(id -u)" -eq 0 ] || as_root="sudo"
  $as_root apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $as_root apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs="$(nproc)"
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs"

if [ "$mode" = render ]; then
  mkdir -p out
  ./build/release/apps/gspm render scenes/cornell-box.json -o out/cornell-box.exr \
    --stats out/cornell-box.json
else
  ctest --preset release -j "$jobs"
fi
