#!/usr/bin/env bash
# Tests `hexapod-log record`, both writers (native, and real lcm-logger), against a real
# publisher inside the test's network namespace: dated names, lossless stop on SIGINT,
# SIGTERM and a terminal-style Ctrl-C to the whole process group, --lcm-url passed through,
# --split-mb, --rotate, bad flags.
set -euo pipefail
bin=${HEXAPOD_BIN:?}
pub=$bin/../tests/log_test_publisher
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

wait_for() {  # wait_for GLOB
  for _ in $(seq 250); do compgen -G "$1" >/dev/null && return 0; sleep 0.02; done
  fail "no file matching $1 appeared"
}

# before LOG... K: distinct seq < K on HEXAPOD_JOINT_STATE over all the files
before() {
  local k=${*: -1} files=("${@:1:$#-1}")
  for f in "${files[@]}"; do
    "$bin/hexapod-log" export "$f" --channel HEXAPOD_JOINT_STATE --format csv | tail -n +2
  done | awk -F, -v k="$k" '$4 < k { seen[$4] = 1 } END { print length(seen) }'
}

# expect N EXPECTED WHAT: the native writer loses nothing; lcm-logger 1.3.1 may drop a few when
# a loaded machine starves it (its 30-message queue), so for it the test checks that the stop
# came after the messages: at least 90 % of those published before it are in the log.
expect() {
  if [ "$writer" = native ]; then
    [ "$1" -eq "$2" ] || fail "$3: $1 of $2 messages published before the stop are in the log"
  else
    [ $(($1 * 10)) -ge $(($2 * 9)) ] || fail "$3: only $1 of $2 (lcm-logger)"
  fi
}

for writer in native lcm-logger; do
  # lcm-logger 1.3.1 drops messages when starved of CPU for a few ms (LCM's 30-message queue,
  # see logger/README.md): it gets a gentler load, so that this test checks the stop only.
  k=1 split=0.2
  [ "$writer" = lcm-logger ] && k=4 split=0.05
  echo "== $writer: dated name, SIGINT after 1500 of 2000 messages at 1 kHz"
  "$bin/hexapod-log" record --writer "$writer" --dir "$work/$writer-a" --prefix run &
  rec=$!
  wait_for "$work/$writer-a/run-*.lcmlog"
  sleep 0.3
  "$pub" --count $((2000 / k)) --rate $((1000 / k)) --signal-pid "$rec" --signal-after $((1500 / k))
  wait "$rec" || fail "record exited with $?"
  files=("$work/$writer-a"/run-*.lcmlog)
  [ "${#files[@]}" -eq 1 ] || fail "expected one file, got ${files[*]}"
  [[ "$(basename "${files[0]}")" =~ ^run-[0-9]{8}-[0-9]{6}\.lcmlog$ ]] || fail "name ${files[0]}"
  n=$(before "${files[0]}" $((1500 / k)))
  expect "$n" $((1500 / k)) SIGINT
  "$bin/hexapod-log" summary "${files[0]}"

  echo "== $writer: SIGTERM, explicit --lcm-url (passed as --lcm-url=URL), --file"
  url='udpm://239.255.76.67:7667?ttl=0'
  "$bin/hexapod-log" record --writer "$writer" -q --dir "$work/$writer-b" --file b.lcmlog --lcm-url "$url" &
  rec=$!
  wait_for "$work/$writer-b/b.lcmlog"
  sleep 0.3
  "$pub" --count $((1500 / k)) --rate $((2000 / k)) --signal-pid "$rec" --signal-after $((1000 / k)) --signal TERM --lcm-url "$url"
  wait "$rec" || fail "record exited with $?"
  n=$(before "$work/$writer-b/b.lcmlog" $((1000 / k)))
  expect "$n" $((1000 / k)) SIGTERM

  echo "== $writer: Ctrl-C to the whole process group (as a terminal sends it)"
  setsid "$bin/hexapod-log" record --writer "$writer" -q --dir "$work/$writer-c" --file c.lcmlog &
  rec=$!
  wait_for "$work/$writer-c/c.lcmlog"
  sleep 0.3
  "$pub" --count $((1500 / k)) --rate $((1000 / k)) --signal-pid=-"$rec" --signal-after $((1000 / k))
  wait "$rec" || fail "record exited with $?"
  n=$(before "$work/$writer-c/c.lcmlog" $((1000 / k)))
  expect "$n" $((1000 / k)) "group SIGINT (did lcm-logger get the signal too?)"

  echo "== $writer: --split-mb: numbered files, nothing lost across them"
  "$bin/hexapod-log" record --writer "$writer" -q --dir "$work/$writer-d" --file d.lcmlog --split-mb "$split" &
  rec=$!
  wait_for "$work/$writer-d/d.lcmlog.00"
  sleep 0.3
  "$pub" --count $((2000 / k)) --rate $((2000 / k)) --signal-pid "$rec" --signal-after $((2000 / k))
  wait "$rec" || fail "record exited with $?"
  files=("$work/$writer-d"/d.lcmlog.*)
  [ "${#files[@]}" -ge 4 ] || fail "expected >= 4 files of $split MB, got ${#files[@]}"
  n=$(before "${files[@]}" $((2000 / k)))
  expect "$n" $((2000 / k)) split

done

echo "== native --rotate 3 --split-mb 0.1: at most 3 files, newest .0"
for run in 1 2; do
  "$bin/hexapod-log" record -q --dir "$work/r" --prefix rot --rotate 3 --split-mb 0.1 &
  rec=$!
  wait_for "$work/r/rot.lcmlog.0"
  sleep 0.3
  "$pub" --count 800 --rate 4000 --signal-pid "$rec" --signal-after 800
  wait "$rec" || fail "record exited with $?"
done
n=$(ls "$work/r" | wc -l)
[ "$n" -eq 3 ] || fail "rotation kept $n files: $(ls "$work/r")"

echo "== --duration stops by itself"
"$bin/hexapod-log" record -q --dir "$work/e" --file e.lcmlog --duration 0.5 || fail "duration"
[ -e "$work/e/e.lcmlog" ] || fail "no file"

echo "== bad flags and a dead logger are clear errors"
if "$bin/hexapod-log" record --split-mb -1 2>"$work/err"; then fail "negative --split-mb accepted"; fi
grep -q "split-mb" "$work/err" || fail "message does not name --split-mb: $(cat "$work/err")"
if "$bin/hexapod-log" record --writer lcm-logger --dir "$work/f" --lcm-logger /nonexistent/lcm-logger 2>"$work/err"; then
  fail "missing lcm-logger accepted"
fi
grep -q "cannot start" "$work/err" || fail "$(cat "$work/err")"
if "$bin/hexapod-log" record --dir "$work/g" --lcm-url 'bogus://x' 2>"$work/err"; then
  fail "bad URL accepted"
fi
grep -q "bogus://x" "$work/err" || fail "$(cat "$work/err")"
echo "record_test: all passed"
