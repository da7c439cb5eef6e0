#!/usr/bin/env bash
# End to end, identification: the servo emulator runs unloaded servos with known parameters
# (a description whose [servo] has no_load_speed 5.0, position_p_gain 1200, backlash 0.008,
# those gains in the servos' tables), `hexapod-servo --identify` measures two joints and
# fits; each fitted value must be within 5 % of the configured one.
source "$(dirname "$0")/lib.sh"
sed -e 's/^no_load_speed = .*/no_load_speed = 5.0/' -e 's/^position_p_gain = .*/position_p_gain = 1200/' \
  -e 's/^backlash = .*/backlash = 0.008/' "$src/config/tigerbug.toml" >"$work/robot.toml"
"$bin/hexapod-servo-emu" --config "$work/robot.toml" --load none --gains description \
  --link "$work/tty" >"$work/emu.log" 2>&1 &
emu=$!
for _ in $(seq 50); do [ -e "$work/tty" ] && break; sleep 0.1; done

# Bad input is refused before anything moves.
set +e
"$bin/hexapod-servo" --port "$work/tty" --identify leg9.hip >"$work/bad.log" 2>&1
[ $? -eq 2 ] || fail "an unknown joint was not refused with exit status 2"
"$bin/hexapod-servo" --port "$work/tty" --identify 1,1 >>"$work/bad.log" 2>&1
[ $? -eq 2 ] || fail "a joint named twice was not refused with exit status 2"
set -e
grep -q "unknown joint 'leg9.hip'" "$work/bad.log" || fail "no message for an unknown joint"

start=$(date +%s)
"$bin/hexapod-servo" --port "$work/tty" --identify 1,leg1_knee --identify-out "$work/servo.toml" \
  2>"$work/identify.log" || { cat "$work/identify.log"; fail "hexapod-servo --identify failed"; }
echo "identified in $(($(date +%s) - start)) s"
cat "$work/identify.log" "$work/servo.toml"
kill "$emu"; wait "$emu" || true

check() {  # check KEY CONFIGURED: the fragment's value within 5 %
  awk -v key="$1" -v want="$2" '
    $1 == key && $2 == "=" { got = $3 + 0; found = 1 }
    END {
      if (!found) { printf "%s missing\n", key; exit 1 }
      err = (got - want) / want * 100
      printf "%s: configured %g, identified %g (%+.2f %%)\n", key, want, got, err
      exit !(err < 5 && err > -5)
    }' "$work/servo.toml" || fail "$1 is not within 5 % of $2"
}
check no_load_speed 5.0
check position_p_gain 1200
check backlash 0.008
# Each joint too, not only the median (the comment table: name id speed P backlash rms).
awk '$1 == "#" && $2 ~ /^leg/ {
       n++
       if ($4 < 4.75 || $4 > 5.25 || $5 < 1140 || $5 > 1260 || $6 < 0.0076 || $6 > 0.0084) bad = 1
     }
     END { exit !(n == 2 && !bad) }' "$work/servo.toml" || fail "a joint's figures are not within 5 %"
echo "PASS"
