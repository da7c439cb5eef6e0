#!/usr/bin/env bash
# End to end, the twin: `hexapod-launch twin-emu` runs the servo emulator in place of the
# robot (its servos at the home pose, where the simulator starts, under the dynamic load) and,
# as the twin profile, the simulator and the servo driver behind one controller while the
# robot stands up and walks. Checks that the comparer publishes the live divergence figure
# (HEXAPOD_TWIN_DIVERGENCE, recorded in the log) and that its measured figures agree with an
# independent interpolation of the logged joint states (here in awk, from the CSV export):
# each hardware sample against the simulator interpolated linearly at its instant,
# 0.02 s x cmd_tick + sample_offset_us, neighbours at most 1.5 periods apart, and only where
# both sides ran the same commands at the same times: each applied the sample's command k
# and the two before it, held k-2 and k-1 for 15 to 25 ms (on its own clock: utime -
# sample_offset_us of its first state of a tick), and the sample is at most 25 ms after k.
source "$(dirname "$0")/lib.sh"
printf "0 stand\n2.5 walk vx=0.04\n8.5 neutral\n9.5 end\n" >"$work/walk.txt"

"$bin/hexapod-launch" twin-emu --var port="$work/tty" --var log_dir="$work" >"$work/launch.log" 2>&1 &
launch=$!
sleep 2
"$bin/hexapod-teleop" --script "$work/walk.txt" --quiet >"$work/teleop.log" 2>&1
kill -INT "$launch"; wait "$launch" || true
grep -q "^\[emu\] slave " "$work/launch.log" || fail "the profile's emulator did not start"
log=$(ls "$work"/twin-*.lcmlog)
grep "twin measured" "$work/launch.log" | tail -1

# The live figure: once a second, finite, over a window with samples in it.
"$bin/hexapod-log" export "$log" --channel HEXAPOD_TWIN_DIVERGENCE --format csv >"$work/div.csv"
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { n++; if ($c["samples"] > 0 && $c["rms_rad"] + 0 == $c["rms_rad"] && $c["rms_rad"] < 1) good++ }
  END { printf "live figures: %d, with samples: %d\n", n, good; exit !(n >= 4 && good >= 3) }' \
  "$work/div.csv" || fail "the comparer did not publish the live divergence"

# The comparer on the log, and the same figure computed here.
"$bin/hexapod-twin-compare" --log "$log" >"$work/offline.txt" || fail "hexapod-twin-compare --log failed"
cat "$work/offline.txt"
tool=$(sed -n 's/^twin measured: \([0-9]*\) samples, rms \([^ ]*\) rad, max \([^ ]*\) rad.*/\1 \2 \3/p' "$work/offline.txt")
"$bin/hexapod-log" export "$log" --channel HEXAPOD_JOINT_STATE --format csv >"$work/states.csv"
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $c["cmd_tick"] >= 0 && $c["sample_offset_us"] >= 0 && !((($c["source"]) SUBSEP $c["cmd_tick"]) in at) {
    at[$c["source"], $c["cmd_tick"]] = $c["utime"] - $c["sample_offset_us"]
    if ($c["source"] == 2) tick[$c["cmd_tick"]] = 1
  }
  function held(s, k,   d) {
    if (!((s SUBSEP k) in at) || !((s SUBSEP (k + 1)) in at)) return 0
    d = at[s, k + 1] - at[s, k]; return d >= 15000 && d <= 25000
  }
  END { for (k in tick) if (held(1, k - 2) && held(1, k - 1) && held(2, k - 2) && held(2, k - 1)) print k }' \
  "$work/states.csv" >"$work/in_step_ticks.txt"
mine=$(awk -F, '
  NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $c["cmd_tick"] >= 0 && $c["sample_offset_us"] >= 0 && ($c["source"] == 1 || $c["source"] == 2) {
    line = (20000 * $c["cmd_tick"] + $c["sample_offset_us"]) " " NR " " $c["source"]
    for (j = 0; j < 18; j++) line = line " " $(c["position_leg1_hip"] + j) " " ($(c["valid_leg1_hip"] + j) == "true")
    print line " " $c["cmd_tick"]
  }' "$work/states.csv" | sort -n -k1,1 -k2,2 | awk -v ticks="$work/in_step_ticks.txt" '
  BEGIN { while ((getline x < ticks) > 0) instep[x] = 1 }
  # The simulator: p = its last sample at time pt, f = its first at pt, q = the next one at t.
  function compare(k, a, x,   j, d, s, any) {  # hardware sample k; a = 0: on sample x (f or q)
    if (!(hc[k] in instep) || ht[k] - 20000 * hc[k] > 25000) return
    any = 0
    for (j = 0; j < 18; j++) {
      if (!hv[k, j]) continue
      if (a == 0) { if (!v[x, j]) continue; s = p[x, j] }
      else { if (!v["p", j] || !v["q", j]) continue; s = p["p", j] + a * (p["q", j] - p["p", j]) }
      d = hp[k, j] - s; sq += d * d; n++; if (d < 0) d = -d; if (d > max) max = d; any = 1
    }
    samples += any
  }
  function keep(x,   j) { for (j = 0; j < 18; j++) { p[x, j] = $(4 + 2 * j); v[x, j] = $(5 + 2 * j) } }
  {
    t = $1
    if ($3 == 2) {                        # hardware: on the last simulator time, else wait
      m++; ht[m] = t; hc[m] = $40
      for (j = 0; j < 18; j++) { hp[m, j] = $(4 + 2 * j); hv[m, j] = $(5 + 2 * j) }
      if (have && t == pt) { compare(m, 0, "f"); m-- }
      next
    }
    if (have && t == pt) { keep("p"); next }  # the same time again: the later one is "before"
    keep("q")
    for (k = 1; k <= m; k++) {            # the hardware samples since the last simulator time
      if (ht[k] == t) compare(k, 0, "q")
      else if (have && t - pt <= 30000) compare(k, (ht[k] - pt) / (t - pt))
    }
    m = 0
    for (j = 0; j < 18; j++) { p["p", j] = p["f", j] = p["q", j]; v["p", j] = v["f", j] = v["q", j] }
    pt = t; have = 1
  }
  END { printf "%d %.6g %.6g\n", samples, sqrt(sq / n), max }')
echo "comparer: samples rms max = $tool; awk: $mine"
[ -n "$tool" ] || fail "no measured line from the comparer"
awk -v a="$tool" -v b="$mine" 'BEGIN {
  split(a, x, " "); split(b, y, " ")
  if (x[1] < 300 || x[1] != y[1]) exit 1
  for (i = 2; i <= 3; i++) { d = x[i] - y[i]; if (d < 0) d = -d; if (d > 1e-5 * y[i] + 1e-9) exit 1 }
}' || fail "the comparer's figures differ from the independent interpolation"
# The driver puts each command on the bus when it arrives (servo_driver/cycle_schedule.h): it
# is applied within a few milliseconds of reaching the logger (median). On a free-running
# 100 Hz timer it was applied anywhere from 0 to 10 ms later, at a phase that held for a run,
# so this fails for most runs of such a driver, not all; servo_process_test's
# TheDriverAppliesACommandAsItArrives times the commands so that it fails every time.
"$bin/hexapod-log" export "$log" --channel HEXAPOD_JOINT_CMD --format csv >"$work/cmds.csv"
delay=$(awk -F, 'FNR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  NR == FNR { if (!($c["tick"] in rx)) rx[$c["tick"]] = $c["log_utime"]; next }
  $c["source"] == 2 && $c["cmd_tick"] >= 0 && $c["sample_offset_us"] >= 0 && !($c["cmd_tick"] in seen) {
    seen[$c["cmd_tick"]] = 1
    if ($c["cmd_tick"] in rx) print $c["utime"] - $c["sample_offset_us"] - rx[$c["cmd_tick"]]
  }' "$work/cmds.csv" "$work/states.csv" | sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')
echo "hardware applies a command ${delay} us after it reaches the logger (median)"
[ -n "$delay" ] && [ "$delay" -lt 3000 ] ||
  fail "the driver applies commands late: median ${delay} us after they arrive (want < 3 ms)"
# Both sides start at home and the emulator holds the standing feet: the whole run stays
# close (about 0.004 rad rms; starting from 2048 ticks under the static load gave 0.014).
awk -v a="$tool" 'BEGIN { split(a, x, " "); exit !(x[2] < 0.01) }' ||
  fail "the twin diverges: rms $(echo "$tool" | cut -d' ' -f2) rad over the whole run (want < 0.01)"
echo "PASS: live divergence published; the comparer agrees with the independent interpolation ($mine)"
