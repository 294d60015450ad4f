#!/bin/bash
# Two runs into one --out at once: the second exits 2 naming the folder and the first run's
# pid, and the first ends as if alone; once it has ended the folder is free again (a killed
# run leaves no lock either: kill -9, then a run into the folder starts). No timing is
# assumed: the first run is frozen (SIGSTOP) as soon as it holds the lock, while the second
# one asks for it, then let go (SIGCONT).
# out_lock.sh TALUS DECK OUT
set -u
talus=$1 deck=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
# hold DIR: start a run into DIR (dt 2e-5: 25,000 steps) and freeze it once it holds the lock; its pid in $held.
hold() {
  "$talus" run "$deck" --out "$1" --quiet --set nscd/dt=2e-5 > "$1.log" 2>&1 &
  held=$!
  for _ in $(seq 2000); do [ -s "$1/.talus.lock" ] && break; sleep 0.005; done
  kill -STOP $held 2> /dev/null || fail "the run into $1 ended before it could be held"
}
hold "$out/run"
first=$held
msg=$("$talus" run "$deck" --out "$out/run" --quiet 2>&1)
rc=$?
kill -CONT $first
[ $rc -eq 2 ] || fail "the second run exited $rc, expected 2: $msg"
grep -Eq "^talus: --out $out/run: another talus run \(pid $first\) is writing there; wait for it or choose another --out$" <<< "$msg" \
  || fail "message: $msg"
wait $first || fail "the first run failed: $(tail -2 "$out/run.log")"
grep -q '"status": "done"' "$out/run/summary.json" || fail "the first run did not end done"
"$talus" run "$deck" --out "$out/run" --quiet --set run/max_steps=5 > /dev/null 2>&1
[ $? -eq 3 ] || fail "the folder is not free after the first run ended"
hold "$out/killed"
kill -9 $held
kill -CONT $held 2> /dev/null
wait $held 2> /dev/null
"$talus" run "$deck" --out "$out/killed" --quiet --set run/max_steps=5 > /dev/null 2>&1
[ $? -eq 3 ] || fail "a killed run left its folder locked"
echo "second run refused (pid $first named); the first ended done; the folder free after it and after a kill -9"
