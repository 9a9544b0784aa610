#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Builds the tests with sanitizers and runs the ones that fit in a CI stage:
#   asan  AddressSanitizer + UndefinedBehaviorSanitizer (+ LeakSanitizer) on the fast test
#         cases of every area (gcc, -O1 -g1, assertions on, no sanitizer recovers)
#   tsan  ThreadSanitizer on the test cases that run with more than one thread (the optimizer's
#         line searches, build slots, per-face derivative loops and preconditioner halves, the
#         CIT builds with Initialization_options::threads = 2)
# Usage: bash scripts/sanitize.sh [asan|tsan|all]      (default: $CIT_SANITIZE, else all)
# Environment: CIT_SANITIZE (asan, tsan or all), CIT_JOBS (default: 2), CIT_ASAN_BUILD_DIR
# (default: build-asan), CIT_TSAN_BUILD_DIR (default: build-tsan), CIT_SANITIZE_CXX (default:
# g++). ccache is used when installed. Both stages run even if the first fails; each prints a
# one-line summary with its time, and the script exits non-zero if a test failed or a
# sanitizer reported anything (the reports are written to <build>/sanitizer-reports/ and
# printed). Suppression files scripts/tsan.supp and scripts/lsan.supp are used when they exist
# (for third-party libraries only, each line commented); none is needed today.
# Cold ccache, 2 cores: ASan+UBSan takes 1110 s of CPU (build 87%, tests 85 s of wall time),
# about 9-10 minutes on idle cores (16 minutes measured beside other builds); TSan takes 210 s
# of CPU (8 minutes measured beside other builds). Measure before adding test cases below.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
repo_root=$(pwd)
stages=${1:-${CIT_SANITIZE:-all}}
jobs=${CIT_JOBS:-2}
cxx=${CIT_SANITIZE_CXX:-g++}
asan_dir=${CIT_ASAN_BUILD_DIR:-$repo_root/build-asan}
tsan_dir=${CIT_TSAN_BUILD_DIR:-$repo_root/build-tsan}

case "$stages" in
  asan | tsan | all) ;;
  *)
    echo "usage: $0 [asan|tsan|all]" >&2
    exit 2
    ;;
esac

# ---- ASan + UBSan selection --------------------------------------------------------------
# Every test executable is built (the build is about 85% of the stage) and every test case runs
# but these, the slow ones under ASan+UBSan at -O1 (CPU times measured on this 2-core machine;
# all the other cases take about 130 s of CPU together, test_optimization half of it):
asan_exclude=(
  # the SHREC landmark pairs (4 cases, [shrec]): orbifold solves, distortion stages and CITs of
  # meshes of 10k+ faces, over a minute of CPU each (the first one did not end in 400 s)
  'orbifold:SHREC'
  # 10 optimizer steps on the vase with 2 threads: ~40 s, a third of all the other cases; the
  # same code runs on the generated pairs of test_optimization (with 1 to 3 threads)
  'optimization:ten optimizer steps on the vase'
)
# test_stress damages the images of each pair CIT_STRESS_RUNS times (40 by default, the vase
# an eighth of that); 8 keep its failure paths (files, builds that fail, overlays) under ASan
# at a fifth of the time
asan_stress_runs=8

# ---- TSan selection ----------------------------------------------------------------------
# Every test case that runs code with threads > 1 (the rest is single-threaded: nothing for
# ThreadSanitizer to find). The orbifold initializer and the demo pairs are not threaded.
# The TSan build has no TBB (CIT_USE_TBB=OFF): libtbb is not instrumented, so TSan does not see
# the synchronization of parallel_for, and it reports TBB's own inlined task bookkeeping
# (start_for, the partitioners, fold_tree) and every per-face result read after the loop as
# races; suppressing them would take patterns over the frames that also call the loop bodies.
# Without TBB, parallel_chunks (map_derivatives.h) runs the same loop bodies over the same
# ranges on std::threads, which TSan sees. CHOLMOD stays on: its OpenMP regions run on the
# calling thread (Serial_openmp_scope, sparse_cholesky.h), so libgomp starts no threads.
tsan_targets=(test_optimization test_compatible)
tsan_tests=(
  'optimization:map derivatives do not depend on the number of threads' # per-face loop
  'optimization:optimizer steps do not depend on the number of threads' # searches, slots
  "optimization:the preconditioner's assembly equals the sparse product" # two halves
  'compatible:two threads build the same CIT'                            # both models at once
  'compatible:energy flips lower the energy of the same images'          # threads = 2 build
)

# ------------------------------------------------------------------------------------------

# a ctest regular expression matching exactly the given test names
exact_names_regex() {
  local name regex=""
  for name in "$@"; do
    name=$(printf '%s' "$name" | sed 's/[][\\.^$*+?(){}|]/\\&/g')
    regex+="${regex:+|}^${name}\$"
  done
  printf '%s' "$regex"
}

configure_and_build() { # build_dir sanitizer_flags cmake_args... [-- targets...] (default: all)
  local dir=$1 flags=$2
  shift 2
  local cmake_args=() targets=()
  while [ "$#" -gt 0 ] && [ "$1" != "--" ]; do
    cmake_args+=("$1")
    shift
  done
  [ "$#" -gt 0 ] && shift
  targets=("$@")
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    cmake_args+=(-G Ninja)
  fi
  if command -v ccache >/dev/null 2>&1; then
    cmake_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  # RelWithDebInfo without NDEBUG: -O1 keeps the sanitized tests fast, CGAL's and Eigen's
  # assertions stay on, and -g1 (line tables) gives the reports their file:line stacks, inlined
  # frames included, for two thirds of the compile time of -g (45 s instead of 66 s of CPU for
  # test_vertex_images.cpp with ASan+UBSan): the build is most of each stage's time
  cmake -S "$repo_root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER="$cxx" \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -fno-omit-frame-pointer" \
    "-DCMAKE_CXX_FLAGS=$flags" "-DCMAKE_EXE_LINKER_FLAGS=$flags" \
    -DCIT_BUILD_TESTS=ON -DCIT_BUILD_EXAMPLES=OFF -DCIT_BUILD_BENCHMARKS=OFF \
    "${cmake_args[@]}"
  if [ "${#targets[@]}" -ne 0 ]; then
    cmake --build "$dir" -j "$jobs" --target "${targets[@]}"
  else
    cmake --build "$dir" -j "$jobs"
  fi
}

# runs ctest in `dir` with the given selection; fails on a test failure or on any sanitizer
# report file in dir/sanitizer-reports
run_tests() { # dir ctest_args...
  local dir=$1 status=0
  shift
  (cd "$dir" && ctest --output-on-failure --no-tests=error -j "$jobs" --timeout 600 "$@") ||
    status=$?
  local reports=()
  mapfile -t reports < <(find "$dir/sanitizer-reports" -type f 2>/dev/null | sort)
  if [ "${#reports[@]}" -ne 0 ]; then
    echo "sanitizer reports:"
    local r
    for r in "${reports[@]}"; do
      printf -- '--- %s\n' "$r"
      head -n 80 "$r"
    done
    [ "$status" -ne 0 ] || status=1
  fi
  return "$status"
}

# ":suppressions=<file>" for scripts/<name>.supp if it exists (none is needed today: TBB
# leaks nothing that LeakSanitizer reports, and the TSan build has no TBB)
suppressions() { # name
  local file=$repo_root/scripts/$1.supp
  if [ -f "$file" ]; then
    printf ':suppressions=%s' "$file"
  fi
}

asan_stage() {
  local flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined"
  configure_and_build "$asan_dir" "$flags" -DCIT_USE_TBB=ON -DCIT_USE_CHOLMOD=ON || return $?
  local logs=$asan_dir/sanitizer-reports
  rm -rf "$logs"
  mkdir -p "$logs"
  ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:halt_on_error=1:log_path=$logs/asan" \
    UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$logs/ubsan" \
    LSAN_OPTIONS="print_suppressions=0$(suppressions lsan)" \
    CIT_STRESS_RUNS=$asan_stress_runs run_tests "$asan_dir" -E "$(printf '%s|' "${asan_exclude[@]}" | sed 's/|$//')"
}

tsan_stage() {
  configure_and_build "$tsan_dir" "-fsanitize=thread" -DCIT_USE_TBB=OFF -DCIT_USE_CHOLMOD=ON \
    -- "${tsan_targets[@]}" || return $?
  local logs=$tsan_dir/sanitizer-reports
  rm -rf "$logs"
  mkdir -p "$logs"
  TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1$(suppressions tsan):log_path=$logs/tsan" \
    run_tests "$tsan_dir" -R "$(exact_names_regex "${tsan_tests[@]}")"
}

summaries=()
failed=0
run_stage() { # name function
  local start=$SECONDS status=0
  printf '\n==== %s ====\n' "$1"
  "$2" || status=$?
  local line
  if [ "$status" -eq 0 ]; then
    line="$1: OK ($((SECONDS - start)) s)"
  else
    line="$1: FAILED with status $status ($((SECONDS - start)) s)"
    failed=1
  fi
  printf '==== %s ====\n' "$line"
  summaries+=("$line")
}

if [ "$stages" = asan ] || [ "$stages" = all ]; then
  run_stage "ASan+UBSan" asan_stage
fi
if [ "$stages" = tsan ] || [ "$stages" = all ]; then
  run_stage "TSan" tsan_stage
fi
printf '\n'
printf '%s\n' "${summaries[@]}"
exit "$failed"
