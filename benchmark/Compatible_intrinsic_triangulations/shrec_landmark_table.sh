#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Landmark-only cit_map runs on the SHREC'07 four-legged animals 381..385: every pair i<j
# (10 pairs), one at a time, each as
#   cit_map --mesh-a DATA/i.off --mesh-b DATA/j.off --landmarks-a DATA/i.vts --landmarks-b DATA/j.vts
# under a wall-clock limit (timeout -s INT: cit_map stops after its current optimizer step and
# still writes report.json; the landmark initialization and the CIT build do not look at SIGINT,
# so a run still there GRACE seconds later is killed and leaves no report) and /usr/bin/time -v
# (peak RSS). Then one CSV and one Markdown table are written from the per-pair report.json
# files; a pair without a report still gets a row (exit code, seconds, peak RSS).
#
# usage: shrec_landmark_table.sh [options]
#   --data DIR       meshes and landmarks (default $SHREC_DATA, else REPO/../shared/data/shrec)
#   --cit-map PATH   the program (default $CIT_MAP, else REPO/build/bin/cit_map)
#   --out DIR        output directory (default /tmp/shrec_landmark_table_DATE); one subdirectory
#                    per pair (cit_map outputs, log.txt, time.txt, exit_code), table.csv, table.md
#   --threads N      cit_map --threads (default 2)
#   --limit SECONDS  wall-clock limit per pair (default 600)
#   --grace SECONDS  time left after the SIGINT before SIGKILL (default 60)
#   --steps N        cit_map --steps (default: none, optimize until converged)
#   --pairs "381-382 383-384"  run only these pairs
#   --initial-map KIND  cit_map --initial-map (tutte or low-distortion; default: cit_map's)
#   --incremental-trials on|off  cit_map --incremental-trials (default: cit_map's)
# exit status: 0 once every pair has run (whatever the pairs' results), 1 missing binary, data
# or /usr/bin/time (apt-get install time), 2 bad command line.
set -u
root=$(cd "$(dirname "$0")/../.." && pwd)
data=${SHREC_DATA:-$root/../shared/data/shrec}
cit_map=${CIT_MAP:-$root/build/bin/cit_map}
out="/tmp/shrec_landmark_table_$(date +%Y%m%d_%H%M%S)"
threads=2 limit=600 grace=60 steps="" pairs="" initial_map="" incremental=""
meshes=(381 382 383 384 385)

usage() { sed -n "4,/^set -u/p" "$0" | sed "\$d; s/^# \{0,1\}//"; exit 0; }
die() { echo "shrec_landmark_table.sh: $1" >&2; exit "${2:-1}"; }
is_uint() { [[ $1 =~ ^[0-9]+$ ]]; }

while [ $# -gt 0 ]; do
  case $1 in
    -h|--help) usage ;;
    --data|--cit-map|--out|--threads|--limit|--grace|--steps|--pairs|--initial-map|--incremental-trials)
      [ $# -ge 2 ] || die "$1 needs a value" 2
      case $1 in
        --data) data=$2 ;; --cit-map) cit_map=$2 ;; --out) out=$2 ;; --threads) threads=$2 ;;
        --limit) limit=$2 ;; --grace) grace=$2 ;; --steps) steps=$2 ;; --pairs) pairs=$2 ;;
        --initial-map) initial_map=$2 ;; --incremental-trials) incremental=$2 ;;
      esac
      shift 2 ;;
    *) die "unknown argument '$1' (see --help)" 2 ;;
  esac
done
{ is_uint "$threads" && [ "$threads" -gt 0 ]; } || die "--threads expects a positive integer" 2
{ is_uint "$limit" && [ "$limit" -gt 0 ]; } || die "--limit expects a positive integer" 2
is_uint "$grace" || die "--grace expects a non-negative integer" 2
[ -z "$steps" ] || is_uint "$steps" || die "--steps expects a non-negative integer" 2
if [ -z "$pairs" ]; then
  for ((x = 0; x < ${#meshes[@]}; ++x)); do
    for ((y = x + 1; y < ${#meshes[@]}; ++y)); do pairs+="${meshes[x]}-${meshes[y]} "; done
  done
fi
for p in $pairs; do [[ $p =~ ^[0-9]+-[0-9]+$ ]] || die "--pairs: '$p' is not I-J" 2; done
[ -n "${pairs// /}" ] || die "--pairs: no pair given" 2

[ -x "$cit_map" ] || die "no executable $cit_map (build the target cit_map)"
[ -x /usr/bin/time ] || die "no /usr/bin/time (apt-get install time)"
for p in $pairs; do
  for m in ${p%-*} ${p#*-}; do
    for f in "$data/$m.off" "$data/$m.vts"; do [ -r "$f" ] || die "missing $f"; done
  done
done
mkdir -p "$out" || die "cannot create $out"

for p in $pairs; do
  i=${p%-*} j=${p#*-} dir=$out/$p
  mkdir -p "$dir" && rm -f "$dir/report.json" "$dir/energy.csv" "$dir/time.txt" "$dir/exit_code"
  echo "$(date +%T) $p: running (limit $limit s)" >&2
  /usr/bin/time -v -o "$dir/time.txt" \
    timeout --foreground -s INT -k "$grace" "$limit" stdbuf -oL \
    "$cit_map" --mesh-a "$data/$i.off" --mesh-b "$data/$j.off" \
    --landmarks-a "$data/$i.vts" --landmarks-b "$data/$j.vts" \
    --out "$dir" --threads "$threads" ${steps:+--steps "$steps"} \
    ${initial_map:+--initial-map "$initial_map"} ${incremental:+--incremental-trials "$incremental"} \
    >"$dir/log.txt" 2>&1
  echo $? >"$dir/exit_code"
  echo "$(date +%T) $p: exit $(cat "$dir/exit_code")" >&2
done

python3 - "$out" "$limit" $pairs <<'EOF'
import csv, json, os, re, sys
out, limit, pairs = sys.argv[1], int(sys.argv[2]), sys.argv[3:]

def get(d, *keys):
    for k in keys:
        d = d.get(k) if isinstance(d, dict) else None
    return d

def num(x, fmt):
    return "" if x is None else format(x, fmt)

cols = ["pair", "CIT built", "status", "exit", "initial energy", "final energy", "steps",
        "failed/total trial builds", "final step size", "seconds", "peak RSS MB",
        "landmark error mean", "landmark error max"]
rows = []
for p in pairs:
    d = os.path.join(out, p)
    read = lambda f: open(os.path.join(d, f)).read() if os.path.exists(os.path.join(d, f)) else ""
    code = read("exit_code").strip()
    code = int(code) if code else None
    try:
        r = json.loads(read("report.json") or "null") or {}
    except ValueError:
        r = {}
    t = read("time.txt")
    rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)", t)
    wall = re.search(r"Elapsed \(wall clock\) time.*: (?:(\d+):)?(\d+):([\d.]+)", t)
    seconds = get(r, "timing_s", "total")
    if seconds is None and wall:
        seconds = 3600 * int(wall.group(1) or 0) + 60 * int(wall.group(2)) + float(wall.group(3))
    step_size = None
    energy_rows = [l.split(",") for l in read("energy.csv").splitlines()[1:] if l]
    if len(energy_rows) > 1:  # row 0 is the initial state
        step_size = float(energy_rows[-1][2])
    status = r.get("status") or "no report"
    opt = get(r, "optimization", "status")
    if opt:
        status += ", " + opt
    if code == 124:
        status += " (time limit)"
    elif code == 137 and seconds is not None and seconds >= limit:
        status += " (killed after the time limit)"
    elif code is not None and code > 128:
        status += f" (killed by signal {code - 128})"
    built = get(r, "energy", "initial") is not None
    o = get(r, "optimization") or {}
    builds = f"{o['cit_builds_failed']}/{o['cit_builds']}" if "cit_builds" in o else ""
    rows.append([p, ("yes" if built else "no") if r else "?", status, "" if code is None else code,
                 num(get(r, "energy", "initial"), ".4f"), num(get(r, "energy", "final"), ".4f"),
                 num(o.get("steps"), "d"), builds, num(step_size, ".3g"), num(seconds, ".1f"),
                 num(int(rss.group(1)) / 1024 if rss else None, ".0f"),
                 num(get(r, "landmark_error", "mean"), ".4f"),
                 num(get(r, "landmark_error", "max"), ".4f")])

with open(os.path.join(out, "table.csv"), "w", newline="") as f:
    csv.writer(f).writerows([cols] + rows)
with open(os.path.join(out, "table.md"), "w") as f:
    f.write("| " + " | ".join(cols) + " |\n|" + "---|" * len(cols) + "\n")
    for row in rows:
        f.write("| " + " | ".join(str(c) for c in row) + " |\n")
print(open(os.path.join(out, "table.md")).read(), end="")
EOF
[ $? -eq 0 ] || die "writing the tables failed"
echo "tables: $out/table.csv $out/table.md" >&2
exit 0
