#!/usr/bin/env bash
# An output folder on a read-only file system (EROFS) or without write permission (EACCES),
# made so by an LD_PRELOAD shim (errno_shim.c), which needs neither mount rights nor a
# non-root user: a new folder cannot be made, and a finished run's folder cannot be written
# again. Each: exit 1, a message naming the path and the system's reason, and the finished
# folder byte for byte as it was (no temporary file left).
#   readonly_out.sh TALUS SHIM DECK OUT
set -euo pipefail
TALUS=$1 SHIM=$2 DECK=$3 OUT=$4
rm -rf "$OUT"; mkdir -p "$OUT"
fail() { echo "FAIL: $*" >&2; exit 1; }
"$TALUS" run "$DECK" --out "$OUT/done" --quiet --set column/max_time=0.01 > /dev/null
before=$(cd "$OUT/done" && find . -type f | sort | xargs sha256sum)
for case in "30|Read-only file system" "13|Permission denied"; do
  code=${case%%|*} reason=${case#*|}
  set +e
  err=$(TALUS_SHIM_DIR="$OUT/shut" TALUS_SHIM_ERRNO=$code LD_PRELOAD="$SHIM" \
        "$TALUS" run "$DECK" --out "$OUT/shut/new" --quiet 2>&1 >/dev/null); rc=$?
  set -e
  [ $rc -eq 1 ] || fail "errno $code, new folder: exit $rc, not 1 ($err)"
  grep -qx "talus: error: filesystem error: cannot create directories: $reason \[$OUT/shut/new\]" <<< "$err" \
    || fail "errno $code, new folder: message '$err'"
  [ ! -e "$OUT/shut" ] || fail "errno $code: $OUT/shut was made"
  set +e
  err=$(TALUS_SHIM_DIR="$OUT/done" TALUS_SHIM_ERRNO=$code LD_PRELOAD="$SHIM" \
        "$TALUS" run "$DECK" --out "$OUT/done" --quiet --set column/max_time=0.01 2>&1 >/dev/null); rc=$?
  set -e
  [ $rc -eq 1 ] || fail "errno $code, finished folder: exit $rc, not 1 ($err)"
  grep -Eqx "talus: error: cannot write $OUT/done/[^ ]+: $reason" <<< "$err" \
    || fail "errno $code, finished folder: message '$err'"
  after=$(cd "$OUT/done" && find . -type f | sort | xargs sha256sum)
  [ "$before" = "$after" ] || fail "errno $code: the finished folder changed"
  echo "errno $code ($reason): exit 1, '$err', the finished folder unchanged"
done
