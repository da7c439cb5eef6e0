#!/usr/bin/env bash
# Tests hexapod-sweep end to end (sweep/main.cpp, sweep/local_run.cpp): bad flags are refused
# by name; a 2-D sweep writes results.csv and the heatmap; a rerun runs nothing and rewrites
# a byte-identical CSV; another sweep with other --jobs gives the same bytes; a sweep killed
# midway keeps its finished points and the rerun runs only the missing ones; a Slurm task
# (the job script run with SLURM_ARRAY_TASK_ID=i) gives point i's row of the local run.
set -euo pipefail
bin=${HEXAPOD_BIN:?}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sweep="$bin/hexapod-sweep"
fail() { echo "FAIL: $*" >&2; exit 1; }

cat >"$work/walk.txt" <<'SCRIPT'
0.0 neutral
0.2 walk vx=0.06
3.2 neutral
3.6 end
SCRIPT
axes=(--axis gait.stride=0.02,0.04,0.06 --axis gait.foot_height=0.01,0.02)

# Refused inputs: non-zero exit, a message naming what is wrong, nothing written.
refuse() {  # refuse EXPECTED-TEXT ARGS...
  local expected=$1; shift
  if out=$("$sweep" "$@" 2>&1); then fail "accepted: $*"; fi
  grep -qF -- "$expected" <<<"$out" || fail "'$*' said '$out', not '$expected'"
}
refuse "--out DIR is required" --script "$work/walk.txt" "${axes[@]}"
refuse "--axis 'gait.stride'" --script "$work/walk.txt" --axis gait.stride --out "$work/bad"
refuse "gait.strid" --script "$work/walk.txt" --axis gait.strid=0.02 --out "$work/bad"
refuse "gait.stride" --script "$work/walk.txt" --axis gait.stride=0.02,-1 --out "$work/bad"
refuse "twice" --script "$work/walk.txt" --axis gait.k_max=8 --axis gait.k_max=9 --out "$work/bad"
refuse "--jobs" --script "$work/walk.txt" --jobs 0 --out "$work/bad"
refuse "--duration" --script "$work/walk.txt" --duration nan --out "$work/bad"
refuse "cannot open" --script "$work/missing.txt" --out "$work/bad"
refuse "no sweep directory" --collect "$work/nowhere"
refuse "--collect DIR takes no other flag" --collect "$work/a" --script "$work/walk.txt"
[ ! -e "$work/bad" ] || fail "a refused sweep wrote $work/bad"

# A 3 x 2 sweep, two at a time.
"$sweep" --script "$work/walk.txt" "${axes[@]}" --jobs 2 --out "$work/a" >/dev/null 2>"$work/a.log"
csv="$work/a/results.csv"
head -1 "$csv" | grep -q '^point,gait.stride,gait.foot_height,distance_m,' || fail "header: $(head -1 "$csv")"
head -1 "$csv" | grep -q ',max_tilt_rad,' || fail "no max_tilt_rad column"
[ "$(tail -n +2 "$csv" | wc -l)" -eq 6 ] || fail "expected 6 rows"
[ "$(sed -n 2p "$csv" | cut -d, -f1-3)" = "0,0.02,0.01" ] || fail "row 0: $(sed -n 2p "$csv")"
[ "$(sed -n 7p "$csv" | cut -d, -f1-3)" = "5,0.06,0.02" ] || fail "row 5: $(sed -n 7p "$csv")"
# Longer strides walk further (column 4 is distance_m).
d0=$(sed -n 2p "$csv" | cut -d, -f4); d4=$(sed -n 6p "$csv" | cut -d, -f4)
awk -v a="$d0" -v b="$d4" 'BEGIN { exit !(b > 1.5 * a) }' || fail "stride 0.06 walked $d4 m, 0.02 $d0 m"
[ -s "$work/a/heatmap.png" ] || fail "no heatmap"
cp "$csv" "$work/a.csv"

# The rerun finds every point done, runs none, and writes the same bytes.
"$sweep" --script "$work/walk.txt" "${axes[@]}" --out "$work/a" >/dev/null 2>"$work/a2.log"
grep -q "6 points, 6 done already, 0 to run" "$work/a2.log" || fail "rerun: $(cat "$work/a2.log")"
cmp "$csv" "$work/a.csv" || fail "the rerun's CSV differs"
"$sweep" --collect "$work/a" >/dev/null
cmp "$csv" "$work/a.csv" || fail "--collect's CSV differs"

# The same sweep elsewhere, one at a time: the same bytes.
"$sweep" --script "$work/walk.txt" "${axes[@]}" --jobs 1 --out "$work/b" >/dev/null 2>&1
cmp "$work/b/results.csv" "$work/a.csv" || fail "another run of the same sweep differs"

# Another plan in the same directory is refused.
refuse "holds another sweep" --script "$work/walk.txt" --axis gait.stride=0.02 --out "$work/a"

# Killed midway (SIGKILL, no chance to clean up): the finished points stay and are not run again.
"$sweep" --script "$work/walk.txt" "${axes[@]}" --duration 12 --jobs 1 --out "$work/c" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  [ "$(ls "$work/c/points" 2>/dev/null | grep -c '^[0-9]*\.json$')" -ge 2 ] && break
  sleep 0.05
done
kill -KILL "$pid"
{ wait "$pid"; } 2>/dev/null || true
sleep 0.2
# The point running then was killed with its parent (PR_SET_PDEATHSIG).
if pgrep -f -- "--out $work/c" >/dev/null; then fail "a child outlived the killed sweep"; fi
done_before=$(ls "$work/c/points" | grep -c '^[0-9]*\.json$')
[ "$done_before" -ge 2 ] && [ "$done_before" -lt 6 ] || fail "killed with $done_before points done"
stat -c '%n %i %Y' "$work"/c/points/*.json >"$work/c.before"
"$sweep" --script "$work/walk.txt" "${axes[@]}" --duration 12 --jobs 2 --out "$work/c" \
  >"$work/c.out" 2>"$work/c.log"
grep -q "6 points, $done_before done already, $((6 - done_before)) to run" "$work/c.log" ||
  fail "resume: $(cat "$work/c.log")"
grep -q "ran $((6 - done_before)) points" "$work/c.out" || fail "resume: $(cat "$work/c.out")"
while read -r name inode mtime; do
  [ "$(stat -c '%i %Y' "$name")" = "$inode $mtime" ] || fail "$name was rewritten by the resume"
done <"$work/c.before"
"$sweep" --script "$work/walk.txt" "${axes[@]}" --duration 12 --jobs 1 --out "$work/d" >/dev/null 2>&1
cmp "$work/c/results.csv" "$work/d/results.csv" || fail "the resumed sweep's CSV differs from a whole run"

# Slurm: the job script runs nothing when written; run as array task 4 it adds point 4, whose
# row equals the local run's.
"$sweep" --script "$work/walk.txt" "${axes[@]}" --slurm --slurm-max-running 2 --out "$work/s" >"$work/s.out"
script="$work/s/sweep.sbatch"
grep -q '^#SBATCH --array=0-5%2$' "$script" || fail "array line: $(grep array "$script")"
[ -z "$(ls "$work/s/points")" ] || fail "--slurm ran points"
if sh "$script" >/dev/null 2>&1; then fail "the job script ran outside an array task"; fi
SLURM_ARRAY_TASK_ID=4 sh "$script" >/dev/null
SLURM_ARRAY_TASK_ID=4 sh "$script" | grep -q "was done already" || fail "task 4 ran twice"
if "$sweep" --collect "$work/s" >/dev/null 2>"$work/s.err"; then fail "--collect hid 5 missing points"; fi
grep -q "5 points missing: 0 1 2 3 5" "$work/s.err" || fail "collect: $(cat "$work/s.err")"
[ "$(grep '^4,' "$work/s/results.csv")" = "$(grep '^4,' "$work/a.csv")" ] ||
  fail "task 4's row differs from point 4 of the local run"
refuse "--point 6" --out "$work/s" --point 6

echo "sweep_cli_test: all checks passed"
