#!/bin/bash
# A run into a full disk: exit 1 naming the reason, and no file under its final name
# half-written. Always through a write shim (LD_PRELOAD: writes under the run folder fail
# with ENOSPC once BUDGET bytes went there; at three budgets, so the disk fills in the
# sample, the snapshots and the checkpoint); also into a real 64 KiB tmpfs where mount is
# allowed. Never skipped.
# full_disk.sh TALUS H5_READABLE SHIM DECK OUT
set -u
talus=$1 checker=$2 shim=$3 deck=$4 out=$5
rm -rf "$out" && mkdir -p "$out"
fail() { echo "FAIL ($1): ${*:2}"; tail -3 "$log"; exit 1; }

# check NAME DIR [ENV...]: run into DIR (with the environment ENV) and judge what it left.
check() {
  local name=$1 dir=$2
  shift 2
  log="$out/$name.log"
  env "$@" "$talus" run "$deck" --out "$dir/run" --quiet --set column/sample_dir="$dir/samples" \
    --set run/snapshot_every=0.01 --set run/checkpoint_every=0.02 > "$log" 2>&1
  local rc=$?
  [ $rc -eq 1 ] || fail "$name" "exit $rc, expected 1"
  grep -q "^talus: error: .*No space left on device" "$log" || fail "$name" "no 'talus: error: ... No space left on device'"
  [ "$(grep -c . "$log")" -le 2 ] || fail "$name" "more than the error was printed ($(grep -c . "$log") lines)"
  for f in $(find "$dir" -name '*.h5'); do "$checker" "$f" > /dev/null || fail "$name" "$f is half-written"; done
  local s="$dir/run/summary.json"
  [ -e "$s" ] && ! /usr/bin/python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$s" && fail "$name" "summary.json is half-written"
  echo "$name: exit 1, '$(grep -o 'talus: error: .*' "$log" | cut -c1-150)', no half-written result"
}

for budget in 3000 300000 1500000; do
  mkdir -p "$out/shim_$budget"
  check "shim_$budget" "$out/shim_$budget" LD_PRELOAD="$shim" TALUS_SHIM_DIR="$out/shim_$budget" TALUS_SHIM_BUDGET=$budget
done
mkdir -p "$out/disk"
if mount -t tmpfs -o size=64k tmpfs "$out/disk" 2>/dev/null; then
  trap 'umount "$out/disk"' EXIT
  head -c 40000 /dev/zero > "$out/disk/fill"
  check tmpfs "$out/disk"
else
  echo "tmpfs: no mount rights here, the shim runs stand"
fi
