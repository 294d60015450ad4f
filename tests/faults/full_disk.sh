#!/bin/bash
# A run into a full disk (a 64 KiB tmpfs, 40 KB taken): exit 1 naming the reason, and no file
# under its final name half-written. Needs mount rights: skipped (77) without them.
# full_disk.sh TALUS H5_READABLE DECK OUT
set -u
talus=$1 checker=$2 deck=$3 out=$4
rm -rf "$out" && mkdir -p "$out/disk"
mount -t tmpfs -o size=64k tmpfs "$out/disk" 2>/dev/null || { echo "cannot mount a tmpfs here: skipped"; exit 77; }
trap 'umount "$out/disk"' EXIT
head -c 40000 /dev/zero > "$out/disk/fill"
"$talus" run "$deck" --out "$out/disk/run" --quiet --set column/sample_dir="$out/disk/samples" \
  --set run/snapshot_every=0.01 > "$out/log.txt" 2>&1
rc=$?
fail() { echo "FAIL: $*"; tail -3 "$out/log.txt"; exit 1; }
[ $rc -eq 1 ] || fail "exit $rc, expected 1"
grep -q "^talus: error: .*No space left on device" "$out/log.txt" || fail "no 'talus: error: ... No space left on device'"
for f in $(find "$out/disk/run" -name '*.h5'); do "$checker" "$f" > /dev/null || fail "$f is half-written"; done
s="$out/disk/run/summary.json"
[ -e "$s" ] && ! /usr/bin/python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$s" && fail "summary.json is half-written"
echo "full disk: exit 1, '$(grep -o 'talus: error: .*' "$out/log.txt" | cut -c1-150)', no half-written result"
