#!/bin/bash
# Two runs into one --out at once: the second exits 2 naming the folder and the first run's
# pid, and the first ends as if alone; once it has ended the folder is free again (a killed
# run leaves no lock either: kill -9, then a run into the folder starts).
# out_lock.sh TALUS DECK OUT
set -u
talus=$1 deck=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
fail() { echo "FAIL: $*"; exit 1; }
"$talus" run "$deck" --out "$out/run" --quiet > "$out/first.log" 2>&1 &
first=$!
for _ in $(seq 200); do [ -s "$out/run/.talus.lock" ] && break; sleep 0.05; done
msg=$("$talus" run "$deck" --out "$out/run" --quiet 2>&1)
rc=$?
[ $rc -eq 2 ] || fail "the second run exited $rc, expected 2: $msg"
grep -Eq "^talus: --out $out/run: another talus run \(pid $first\) is writing there; wait for it or choose another --out$" <<< "$msg" \
  || fail "message: $msg"
wait $first || fail "the first run failed: $(tail -2 "$out/first.log")"
grep -q '"status": "done"' "$out/run/summary.json" || fail "the first run did not end done"
"$talus" run "$deck" --out "$out/run" --quiet --set run/max_steps=5 > /dev/null 2>&1
[ $? -eq 3 ] || fail "the folder is not free after the first run ended"
"$talus" run "$deck" --out "$out/killed" --quiet > /dev/null 2>&1 &
k=$!
for _ in $(seq 200); do [ -s "$out/killed/.talus.lock" ] && break; sleep 0.05; done
kill -9 $k; wait $k 2>/dev/null
"$talus" run "$deck" --out "$out/killed" --quiet --set run/max_steps=5 > /dev/null 2>&1
[ $? -eq 3 ] || fail "a killed run left its folder locked"
echo "second run refused (pid $first named); the folder free after the first ended and after a kill -9"
