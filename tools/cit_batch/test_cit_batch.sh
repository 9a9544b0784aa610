#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Tests of cit_batch (CTest cit_batch:CASE): test_cit_batch.sh CASE CIT_BATCH CIT_MAP WORK_DIR
#   local      a list of three pairs (two small demos, one with a missing mesh), two at a time:
#              statuses, per-pair files, the CSV and Markdown tables
#   resume     a finished pair is not run again, a pair without a result is; --rerun runs all
#   slurm      the same list as Slurm array tasks (cit_batch.sbatch with SLURM_ARRAY_TASK_ID
#              set as Slurm sets it), then --summarize
#   parallel   the same list through GNU parallel (-S : is this machine, as a host of --sshlogin)
#   interrupt  SIGTERM stops the running pair cleanly and leaves it to the next run
#   bad_input  malformed lists and options are refused with exit 2 and a message naming the
#              file and line
set -euo pipefail
case_name=$1 cit_batch=$2 cit_map=$3 work=$4/$1
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
rm -rf "$work"
mkdir -p "$work"
cd "$work"

fail() {
  echo "FAILED: $*" >&2
  exit 1
}

write_list() {
  cat > pairs.csv <<'CSV'
# two generated pairs and one with a missing mesh
name,mesh_a,mesh_b,map_ab,map_ba,options
torus,,,,,"--demo genus1 --demo-faces 200 --steps 2"
ellipsoid,,,,,--demo genus0 --demo-faces 200 --steps 0
missing,no_such_mesh.off,no_such_mesh_either.off,a.txt,b.txt,
CSV
}

# checks OUT/summary.csv against the expected statuses of the list
check_summary() { # OUT
  local out=$1
  [ -f "$out/summary.csv" ] || fail "no $out/summary.csv"
  [ -f "$out/summary.md" ] || fail "no $out/summary.md"
  local header
  header=$(head -n 1 "$out/summary.csv")
  [ "$header" = "name,status,cit_built,initial_energy,final_energy,optimization,steps,failed_trials,trials,landmark_error_max,wall_s,peak_memory_mb,exit_code" ] ||
    fail "summary.csv header: $header"
  [ "$(wc -l < "$out/summary.csv")" -eq 4 ] || fail "summary.csv: expected 3 rows"
  grep -q '^torus,ok,yes,[0-9.e+-]*,[0-9.e+-]*,max_steps,2,[0-9]*,[0-9]*,,[0-9.e+-]*,[0-9.e+-]*,0$' "$out/summary.csv" ||
    fail "torus row: $(grep '^torus' "$out/summary.csv")"
  grep -q '^ellipsoid,ok,yes,[0-9.e+-]*,[0-9.e+-]*,,,,,,[0-9.e+-]*,[0-9.e+-]*,0$' "$out/summary.csv" ||
    fail "ellipsoid row: $(grep '^ellipsoid' "$out/summary.csv")"
  grep -q '^missing,input_error,,,,,,,,,[0-9.e+-]*,[0-9.e+-]*,2$' "$out/summary.csv" ||
    fail "missing row: $(grep '^missing' "$out/summary.csv")"
  grep -q '^| torus | ok | yes |' "$out/summary.md" || fail "summary.md: $(cat "$out/summary.md")"
  for p in torus ellipsoid missing; do
    for f in batch.json log.txt report.json; do
      [ -f "$out/pairs/$p/$f" ] || fail "no $out/pairs/$p/$f"
    done
  done
  grep -q '"peak_memory_mb": [1-9]' "$out/pairs/torus/batch.json" || fail "no peak memory"
  grep -q 'no_such_mesh.off' "$out/pairs/missing/log.txt" || fail "the log does not name the file"
}

case "$case_name" in
local)
  write_list
  "$cit_batch" --jobs 2 --threads 1 --cit-map "$cit_map" pairs.csv out > stdout.txt ||
    fail "exit $? $(cat stdout.txt)"
  grep -q "3 pair(s) to run, 0 already finished, 2 at a time" stdout.txt || fail "$(cat stdout.txt)"
  check_summary out
  [ -f out/pairs/torus/energy.csv ] || fail "cit_map's outputs are not in the pair's directory"
  ;;
resume)
  write_list
  "$cit_batch" --quiet --jobs 2 --threads 1 --cit-map "$cit_map" pairs.csv out
  before=$(stat -c %y out/pairs/torus/report.json)
  rm out/pairs/ellipsoid/batch.json # as if interrupted
  sleep 1
  "$cit_batch" --jobs 2 --threads 1 --cit-map "$cit_map" pairs.csv out > stdout.txt
  grep -q "1 pair(s) to run, 2 already finished" stdout.txt || fail "$(cat stdout.txt)"
  after=$(stat -c %y out/pairs/torus/report.json)
  [ "$before" = "$after" ] || fail "a finished pair was run again"
  check_summary out
  "$cit_batch" --rerun --jobs 2 --threads 1 --cit-map "$cit_map" pairs.csv out > stdout.txt
  grep -q "3 pair(s) to run, 0 already finished" stdout.txt || fail "--rerun: $(cat stdout.txt)"
  ;;
slurm)
  write_list
  n=$("$cit_batch" --rows pairs.csv)
  [ "$n" = 3 ] || fail "--rows printed '$n'"
  if env -u SLURM_ARRAY_TASK_ID bash "$here/cit_batch.sbatch" pairs.csv out 2> err.txt; then
    fail "the array script ran outside an array task"
  fi
  grep -q "not a Slurm array task" err.txt || fail "$(cat err.txt)"
  for k in $(seq "$n"); do
    SLURM_ARRAY_TASK_ID=$k SLURM_CPUS_PER_TASK=1 CIT_BATCH="$cit_batch" \
      bash "$here/cit_batch.sbatch" --quiet --cit-map "$cit_map" pairs.csv out
  done
  [ ! -f out/summary.csv ] || fail "an array task wrote the table"
  "$cit_batch" --summarize --quiet pairs.csv out
  check_summary out
  ;;
parallel)
  if ! command -v parallel > /dev/null; then
    echo "SKIPPED: GNU parallel is not installed"
    exit 77
  fi
  write_list
  n=$("$cit_batch" --rows pairs.csv)
  parallel --will-cite -S : --jobs 2 "$cit_batch" --quiet --threads 1 --cit-map "$cit_map" \
    --row {} pairs.csv out ::: $(seq "$n")
  "$cit_batch" --summarize --quiet pairs.csv out
  check_summary out
  ;;
interrupt)
  # SIGTERM to cit_batch alone: passed on to the running cit_map, which stops after its step;
  # the pair is left unfinished and the next run runs it again
  printf 'name,options\nslow,--demo genus1 --demo-faces 3000\n' > pairs.csv
  "$cit_batch" --threads 1 --cit-map "$cit_map" pairs.csv out > stdout.txt 2> stderr.txt &
  pid=$!
  for _ in $(seq 600); do
    [ -f out/pairs/slow/energy.csv ] && [ "$(wc -l < out/pairs/slow/energy.csv)" -ge 3 ] && break
    sleep 0.1
  done
  [ -f out/pairs/slow/energy.csv ] || fail "the pair did not start optimizing"
  kill -TERM "$pid"
  rc=0
  wait "$pid" || rc=$?
  [ "$rc" -eq 1 ] || fail "exit $rc after SIGTERM, expected 1 ($(cat stderr.txt))"
  grep -q "slow: interrupted, left unfinished" stderr.txt || fail "$(cat stderr.txt)"
  [ ! -f out/pairs/slow/batch.json ] || fail "an interrupted pair has a batch.json"
  grep -q '"status": "cancelled"' out/pairs/slow/report.json ||
    fail "cit_map did not stop cleanly: $(grep -m1 status out/pairs/slow/report.json)"
  printf 'name,options\nslow,--demo genus1 --demo-faces 300 --steps 2\n' > pairs.csv
  "$cit_batch" --threads 1 --cit-map "$cit_map" pairs.csv out > stdout.txt
  grep -q "1 pair(s) to run, 0 already finished" stdout.txt || fail "$(cat stdout.txt)"
  [ -f out/pairs/slow/batch.json ] || fail "the pair was not finished"
  ;;
bad_input)
  expect_refused() { # message-pattern, then the arguments
    local pattern=$1
    shift
    local rc=0
    "$cit_batch" "$@" > out.txt 2> err.txt || rc=$?
    [ "$rc" -eq 2 ] || fail "$* : exit $rc, expected 2 ($(cat err.txt))"
    grep -q -- "$pattern" err.txt || fail "$* : message '$(cat err.txt)', expected '$pattern'"
  }
  printf 'name,mesh,options\nx,a.off,\n' > unknown_column.csv
  expect_refused "unknown_column.csv:1: unknown column 'mesh'" unknown_column.csv out
  printf 'name,options\nx,\nx,\n' > duplicate.csv
  expect_refused "duplicate.csv:3: name 'x' already used on line 2" duplicate.csv out
  printf 'name,options\n"x,\n' > quote.csv
  expect_refused "quote.csv:2: unclosed quote" quote.csv out
  printf 'name,options\nx,a,b\n' > fields.csv
  expect_refused "fields.csv:2: 3 fields, the header has 2" fields.csv out
  printf 'name,options\n../x,\n' > name.csv
  expect_refused "name.csv:2: name '../x'" name.csv out
  printf '# nothing\n' > empty.csv
  expect_refused "empty.csv: no header line" empty.csv out
  printf 'name,options\nx,\n' > one.csv
  expect_refused "has 1 data rows" --row 2 one.csv out
  expect_refused "--jobs: expected" --jobs 0 one.csv out
  expect_refused "cannot read file" no_such_list.csv out
  touch a_file
  expect_refused "exists and is not a directory" one.csv a_file
  expect_refused "unknown option --frobnicate" --frobnicate one.csv out
  ;;
*)
  fail "unknown case $case_name"
  ;;
esac
echo "cit_batch:$case_name passed"
