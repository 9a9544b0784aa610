#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Installs everything needed to build, test and document the package on Debian 12 (bookworm).
# Used by README.md and by .ci/run, so both install exactly the same list.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache # toolchain
  libcgal-dev libeigen3-dev libboost-dev libgmp-dev libmpfr-dev libtbb-dev # libraries
  catch2 # test framework (2.13)
  libsuitesparse-dev libopenblas0-serial # optional: CHOLMOD factorizations with a serial BLAS
  libstb-dev # PNG output of the renderer of cit_map and the examples (stb_image_write.h, stb_image.h)
  nlohmann-json3-dev parallel # tools/: cit_map writes report.json, cit_batch reads it; its GNU parallel test
  doxygen clang-format # documentation and format check
  clang libclang-rt-14-dev llvm-14 # fuzzing (scripts/fuzz.sh): libFuzzer, sanitizers, llvm-cov
)

run_as_root=()
if [ "$(id -u)" -ne 0 ]; then
  run_as_root=(sudo)
fi

export DEBIAN_FRONTEND=noninteractive
"${run_as_root[@]}" apt-get update
"${run_as_root[@]}" apt-get install -y --no-install-recommends "${packages[@]}"
