#!/usr/bin/env bash
# A non-C locale (de_DE.UTF-8: decimal comma, made with localedef into OUT/loc, so the machine
# needs no installed locale): the deck reads the same numbers, summary.json stays JSON with
# decimal points, and the run ends in the state the C locale gives, bit for bit.
#   locale.sh TALUS DECK OUT
set -euo pipefail
TALUS=$1 DECK=$2 OUT=$3
rm -rf "$OUT"; mkdir -p "$OUT/loc"
fail() { echo "FAIL: $*" >&2; exit 1; }
localedef -i de_DE -f UTF-8 "$OUT/loc/de_DE.UTF-8" 2>/dev/null || [ -d "$OUT/loc/de_DE.UTF-8" ] \
  || fail "localedef could not make de_DE.UTF-8 (Debian package locales: cmake/bootstrap.sh installs it)"
export LOCPATH="$OUT/loc"
[ "$(LC_ALL=de_DE.UTF-8 /usr/bin/printf '%.2f' 3.25)" = "3,25" ] || fail "de_DE.UTF-8 does not write a decimal comma"
for loc in C de_DE.UTF-8; do
  LC_ALL=$loc LANG=$loc "$TALUS" check "$DECK" --print > "$OUT/$loc.yaml" 2> "$OUT/$loc.err" \
    || fail "talus check under $loc: $(cat "$OUT/$loc.err")"
  LC_ALL=$loc LANG=$loc "$TALUS" run "$DECK" --out "$OUT/$loc" --quiet > /dev/null 2> "$OUT/$loc.err" \
    || fail "talus run under $loc: $(cat "$OUT/$loc.err")"
done
cmp -s "$OUT/C.yaml" "$OUT/de_DE.UTF-8.yaml" \
  || fail "the resolved deck differs under de_DE: $(diff "$OUT/C.yaml" "$OUT/de_DE.UTF-8.yaml" | head -5)"
/usr/bin/python3 - "$OUT" <<'PY'
import csv, json, sys
out = sys.argv[1]
c, de = (json.load(open(f"{out}/{k}/summary.json")) for k in ("C", "de_DE.UTF-8"))  # fails on a decimal comma
for key in ("state_hash", "collapse.runout", "time", "energy.E0"):
    if key in c and c[key] != de[key]:
        sys.exit(f"FAIL: {key}: {c[key]} (C) against {de[key]} (de_DE)")
rows = list(csv.reader(open(f"{out}/de_DE.UTF-8/series.csv")))
if "state_hash" not in c:
    sys.exit("FAIL: no state_hash in the C run's summary.json")
if any(len(r) != len(rows[0]) for r in rows) or not all(float(x) == float(x) for r in rows[1:] for x in r):
    sys.exit("FAIL: series.csv under de_DE is not C-formatted (a row of another width, or not a number)")
print(f"de_DE.UTF-8: resolved deck identical, state_hash {de['state_hash']} as in C, summary.json and series.csv with decimal points")
PY
