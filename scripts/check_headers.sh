#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Compiles every public header of the package alone (g++ -fsyntax-only, warnings as errors), so
# that a header relying on another being included first is found: the tests and examples include
# several headers each, which can hide a missing include.
# Environment: CIT_JOBS (default: 2), CXX (default: g++).
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs=${CIT_JOBS:-2}
cxx=${CXX:-g++}
command=("$cxx" -std=c++17 -fsyntax-only -Wall -Wextra -Wpedantic -Werror -frounding-math -Iinclude
  -isystem /usr/include/eigen3 -isystem /usr/include/suitesparse)

mapfile -t headers < <(cd include && find CGAL -name '*.h' -not -path '*/internal/*' | sort)
echo "checking ${#headers[@]} public headers with $cxx"
check_one() { # header compiler flags...
  local header=$1 log
  log=$(printf '#include <%s>\n' "$header" | "${@:2}" -x c++ - 2>&1) || {
    printf 'NOT SELF-CONTAINED: %s\n%s\n' "$header" "$log" | head -n 30
    return 1
  }
  printf 'ok: %s\n' "$header"
}
export -f check_one
printf '%s\n' "${headers[@]}" | xargs -P "$jobs" -I{} bash -c 'check_one "$@"' _ {} "${command[@]}"
