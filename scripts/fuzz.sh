#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Builds and runs the libFuzzer targets of the readers of untrusted input (vertex images,
# landmarks, OBJ with texture coordinates) from test/Compatible_intrinsic_triangulations/fuzz.
#
#   bash scripts/fuzz.sh [run]     build with clang (-O1 -g, libFuzzer + ASan + UBSan), replay
#                                  every saved regression input once, then fuzz each target for
#                                  CIT_FUZZ_SECONDS seconds, one after the other on one core
#   bash scripts/fuzz.sh coverage  build with llvm source-based coverage, replay the seed corpus
#                                  and the inputs the fuzz runs found, print the line coverage of
#                                  the reader headers
#   bash scripts/fuzz.sh corpus    regenerate the committed seed corpus from the shared data
#
# Environment:
#   CIT_FUZZ_SECONDS     fuzzing time per target (default 40; e.g. 600 for a longer local run)
#   CIT_FUZZ_TARGETS     targets to run (default: "vertex_images landmarks obj_texture_coordinates
#                        checkpoint cit_map_options")
#   CIT_FUZZ_DIR         build and work directory (default ${TMPDIR:-/tmp}/cit_fuzz); the inputs a
#                        run finds are kept in $CIT_FUZZ_DIR/work/corpus/<target> for the next run
#   CIT_FUZZ_COVERAGE=1  with "run": print the coverage report afterwards
#   CIT_FUZZ_BUILD_JOBS  parallel compile jobs (default 2)
#   CIT_SHARED_DATA_DIR  the shared data, for "corpus" (default ../shared/data from the root)
#   CXX                  the clang++ to use (default clang++)
#
# Exits non-zero on any finding (crash, sanitizer report, leak, timeout, out of memory, broken
# invariant) and prints where the input was saved. To keep a finding as a regression test, fix
# the reader and copy the input into fuzz/regressions/<target>/.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
fuzz_src="$root/test/Compatible_intrinsic_triangulations/fuzz"
mode="${1:-run}"
seconds="${CIT_FUZZ_SECONDS:-40}"
read -r -a targets <<<"${CIT_FUZZ_TARGETS:-vertex_images landmarks obj_texture_coordinates checkpoint cit_map_options}"
dir="${CIT_FUZZ_DIR:-${TMPDIR:-/tmp}/cit_fuzz}"
jobs="${CIT_FUZZ_BUILD_JOBS:-2}"
shared="${CIT_SHARED_DATA_DIR:-$root/../shared/data}"
cxx="${CXX:-clang++}"
work="$dir/work"

# Largest input per target: a valid file on the targets' small fixed meshes takes a few hundred
# bytes (images, landmarks) to a few kilobytes (OBJ with texture coordinates); larger inputs only
# slow the fuzzer down.
max_len() {
  case "$1" in
  vertex_images) echo 4096 ;;
  landmarks) echo 4096 ;;
  obj_texture_coordinates) echo 8192 ;;
  checkpoint) echo 65536 ;; # the seeds: checkpoints of a few steps on a small pair, ~20-40 kB
  cit_map_options) echo 1024 ;;
  *) echo "unknown fuzz target '$1'" >&2 && exit 2 ;;
  esac
}

header_of() {
  case "$1" in
  vertex_images) echo "$root/include/CGAL/Compatible_intrinsic_triangulations/IO/vertex_images.h" ;;
  landmarks) echo "$root/include/CGAL/Compatible_intrinsic_triangulations/IO/landmarks.h" ;;
  obj_texture_coordinates)
    echo "$root/include/CGAL/Compatible_intrinsic_triangulations/IO/OBJ_texture_coordinates.h"
    ;;
  checkpoint) echo "$root/include/CGAL/Compatible_intrinsic_triangulations/internal/optimizer.h" ;;
  cit_map_options) echo "$root/tools/cit_map/options.cpp" ;;
  esac
}

# build <build dir> <extra cmake arguments...> -- <targets...>
build() {
  local build_dir="$1"
  shift
  local args=()
  while [ "$1" != "--" ]; do
    args+=("$1")
    shift
  done
  shift
  local generator=()
  if command -v ninja >/dev/null; then
    generator=(-G Ninja)
  fi
  cmake -S "$fuzz_src" -B "$build_dir" "${generator[@]}" -DCMAKE_CXX_COMPILER="$cxx" "${args[@]}" \
    >"$dir/cmake.log" 2>&1 || {
    cat "$dir/cmake.log"
    exit 1
  }
  cmake --build "$build_dir" -j "$jobs" --target "$@"
}

# ASan reports leaks at the end of each input; UBSan aborts with a stack trace. The quarantine
# (freed memory kept unusable to catch a use after free) is 16 MB instead of 256: an input
# allocates and frees at most a few MB, so that a use after free within one input is still
# caught, while with the default the checkpoint target spent a third of its time faulting in
# fresh pages.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0:quarantine_size_mb=16}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

run_mode() {
  local start=$SECONDS
  local names=()
  for t in "${targets[@]}"; do
    max_len "$t" >/dev/null
    names+=("fuzz_$t")
  done
  echo "== build (clang, libFuzzer + ASan + UBSan) in $dir/build"
  build "$dir/build" -- "${names[@]}"
  local bin="$dir/build/bin"
  local build_time=$((SECONDS - start))

  local failed=0
  echo "== regression inputs"
  for t in "${targets[@]}"; do
    local n=0
    for input in "$fuzz_src/regressions/$t"/*; do
      [ -f "$input" ] || continue
      case "$(basename "$input")" in README* | .*) continue ;; esac
      n=$((n + 1))
      if ! "$bin/fuzz_$t" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=256 "$input" \
        >"$dir/regression.log" 2>&1; then
        echo "FAIL $t: $input"
        tail -n 30 "$dir/regression.log"
        failed=1
      fi
    done
    echo "$t: $n regression input(s) replayed"
  done

  echo "== fuzzing, ${seconds} s per target"
  local summary=()
  for t in "${targets[@]}"; do
    mkdir -p "$work/corpus/$t" "$work/artifacts/$t"
    local log="$work/$t.log"
    local status=0
    # The first corpus directory receives the new inputs; the committed seeds are only read.
    # -malloc_limit_mb: a single allocation of more than 256 MB from an input of at most a few
    # kilobytes is a finding (e.g. a count field that makes a reader reserve memory).
    "$bin/fuzz_$t" -max_total_time="$seconds" -max_len="$(max_len "$t")" -timeout=10 \
      -rss_limit_mb=2048 -malloc_limit_mb=256 -print_final_stats=1 \
      -artifact_prefix="$work/artifacts/$t/" "$work/corpus/$t" "$fuzz_src/corpus/$t" \
      >"$log" 2>&1 || status=$?
    local execs cov
    execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)"
    cov="$(grep -Eo 'cov: [0-9]+ ft: [0-9]+' "$log" | tail -n 1 || true)"
    if [ "$status" -ne 0 ]; then
      failed=1
      echo "FINDING in $t (exit status $status), log: $log"
      grep -E 'ERROR|runtime error|fuzz invariant|SUMMARY|deadly signal|Test unit written' "$log" \
        | head -n 20 || true
      tail -n 40 "$log"
      local artifact
      artifact="$(sed -n 's/.*Test unit written to //p' "$log" | tail -n 1)"
      echo "crashing input saved as: ${artifact:-(none, see the log)}"
      summary+=("$t: FINDING after ${execs:-?} executions, input ${artifact:-?}")
    else
      summary+=("$t: ${execs:-?} executions in ${seconds} s without a finding (${cov:-cov ?})")
    fi
  done

  echo "== summary"
  printf '%s\n' "${summary[@]}"
  echo "build ${build_time} s, total $((SECONDS - start)) s"
  if [ "${CIT_FUZZ_COVERAGE:-0}" = "1" ]; then
    coverage_mode
  fi
  return "$failed"
}

coverage_mode() {
  local profdata llvm_cov
  profdata="$(command -v llvm-profdata || command -v llvm-profdata-14)"
  llvm_cov="$(command -v llvm-cov || command -v llvm-cov-14)"
  local names=()
  for t in "${targets[@]}"; do
    names+=("fuzz_$t")
  done
  echo "== build (clang, source-based coverage) in $dir/build-coverage"
  build "$dir/build-coverage" -DCIT_FUZZ_COVERAGE=ON -- "${names[@]}"
  local bin="$dir/build-coverage/bin" cov="$dir/coverage"
  rm -rf "$cov"
  mkdir -p "$cov"
  echo "== line coverage of the reader headers (seed corpus + inputs found by earlier runs)"
  for t in "${targets[@]}"; do
    local dirs=("$fuzz_src/corpus/$t")
    [ -d "$work/corpus/$t" ] && dirs+=("$work/corpus/$t")
    [ -d "$fuzz_src/regressions/$t" ] && dirs+=("$fuzz_src/regressions/$t")
    LLVM_PROFILE_FILE="$cov/$t-%p.profraw" "$bin/fuzz_$t" -runs=0 "${dirs[@]}" \
      >"$cov/$t.log" 2>&1
    "$profdata" merge -sparse "$cov/$t"-*.profraw -o "$cov/$t.profdata"
    local header
    header="$(header_of "$t")"
    # only the functions the target instantiates count (templates never used are not compiled)
    "$llvm_cov" report "$bin/fuzz_$t" -instr-profile="$cov/$t.profdata" "$header" \
      >"$cov/$t.report"
    # columns of a file row: name, regions (3), functions (3), lines (total, missed, cover),
    # branches (3)
    local lines
    lines="$(awk '$1 ~ /\.h$/ {print $(NF-5), "lines,", $(NF-4), "missed,", $(NF-3)}' \
      "$cov/$t.report" | tail -n 1)"
    echo "$t: $(basename "$header"): $lines line coverage"
    "$llvm_cov" report "$bin/fuzz_$t" -instr-profile="$cov/$t.profdata" -show-functions "$header" \
      | c++filt | grep -E '(read_|check_vertex_pair|write_)' \
      | awk '{printf "    %5s lines, %4s missed, %7s: ", $(NF-5), $(NF-4), $(NF-3);
              name = $1; for(i = 2; i <= NF - 9; ++i) name = name " " $i;
              sub(/\(.*/, "", name); sub(/<.*/, "", name); print name}' || true
  done
  echo "HTML: $llvm_cov show <bin> -instr-profile=$cov/<target>.profdata -format=html" \
    "-output-dir=$cov/html <header>"
}

corpus_mode() {
  echo "== build the seed generator in $dir/build"
  build "$dir/build" -- make_corpus make_corpus_state
  if [ ! -d "$shared" ]; then
    echo "warning: no shared data at $shared, the corpus gets the hand-written seeds only" >&2
  fi
  "$dir/build/bin/make_corpus" "$fuzz_src/corpus" "$shared"
  "$dir/build/bin/make_corpus_state" "$fuzz_src/corpus"
}

mkdir -p "$dir"
case "$mode" in
run) run_mode ;;
coverage) coverage_mode ;;
corpus) corpus_mode ;;
*)
  echo "usage: $0 [run|coverage|corpus]" >&2
  exit 2
  ;;
esac
