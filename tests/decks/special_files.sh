#!/bin/bash
# Files that are not decks, or nested deeper than any deck, get exit 2 and a message naming
# the file and the reason, within 20 s each (a FIFO and /dev/zero were read without end);
# and a deck and an output folder whose paths have spaces run.
#   special_files.sh TALUS OUT GOOD_DECK ERRNO_SHIM
set -u
talus=$1 out=$2 good=$3 shim=$4
rm -rf "$out" && mkdir -p "$out"
fails=0
expect() {  # expect FILE MESSAGE-REGEX
  local msg rc
  msg=$(timeout 20 "$talus" check "$1" 2>&1)
  rc=$?
  if [ $rc -ne 2 ] || ! grep -Eq "^talus: deck $(printf '%s' "$1" | sed 's/[.[\*^$/]/\\&/g'): $2\$" <<< "$msg"; then
    echo "FAIL: $1: exit $rc, '$msg' (wanted exit 2 and '$2')"
    fails=$((fails + 1))
  else
    echo "ok: $1: $msg"
  fi
}
mkfifo "$out/fifo.yaml"
expect "$out/fifo.yaml" "not a regular file \(a FIFO, device or socket\): a deck is read from a file"
expect /dev/zero "not a regular file \(a FIFO, device or socket\): a deck is read from a file"
mkdir "$out/dir.yaml"
expect "$out/dir.yaml" "cannot open the file \(a directory, not a deck\)"
truncate -s 5M "$out/huge.yaml"
expect "$out/huge.yaml" "5242880 bytes, more than a deck can be \(the limit is 4 MiB\)"
truncate -s 1G "$out/one_gb.yaml"  # sparse: refused from its size, before a byte is read
expect "$out/one_gb.yaml" "1073741824 bytes, more than a deck can be \(the limit is 4 MiB\)"
{ printf "talus:\n  run:\n    title: '"; head -c 1000000 /dev/zero | tr '\0' a; printf "'\n"; } > "$out/long_line.yaml"
expect "$out/long_line.yaml" "line 3: longer than 10000 characters: no deck value needs that"
# Deep nesting: 1,400 block levels under a free-form sublist (fluid/belos, handed to Belos)
# and 380,000 flow brackets over as many lines, each within the size and line limits.
/usr/bin/python3 - "$out" <<'PY'
import sys
out = sys.argv[1]
head = ["talus:", "  scene:", "    kind: fluid", "  fluid:", "    case: rest", "    solver: belos", "    belos:"]
n = 1400
body = [" " * (2 * (i + 3)) + "k%d:" % i for i in range(n)] + [" " * (2 * (n + 3)) + "x: 1"]
open(out + "/deep_block.yaml", "w").write("\n".join(head + body) + "\n")
n = 380000
open(out + "/deep_flow.yaml", "w").write("talus:\n  run:\n    seed: " + "   [\n" * n + "   ]\n" * n)
PY
expect "$out/deep_block.yaml" "key 'fluid/belos/k0': not a parameter of Belos GMRES"
expect "$out/deep_flow.yaml" "not a valid YAML deck: error: Parser failure at line 4 column 4 of parseYamlStream"
# Unreadable: mode 000, and the errno shim refusing the read with EACCES (root reads a
# mode-000 file; the shim stops every user).
printf 'talus:\n  run:\n    seed: 1\n' > "$out/unreadable.yaml" && chmod 000 "$out/unreadable.yaml"
LD_PRELOAD=$shim TALUS_SHIM_DIR="$out/unreadable.yaml" TALUS_SHIM_ERRNO=13 TALUS_SHIM_READS=1 \
  expect "$out/unreadable.yaml" "cannot open the file \(Permission denied\)"
mkdir -p "$out/a deck dir"
cp "$good" "$out/a deck dir/my deck.yaml"
if "$talus" run "$out/a deck dir/my deck.yaml" --out "$out/out dir/run 1" --quiet && [ -s "$out/out dir/run 1/summary.json" ]; then
  echo "ok: paths with spaces run"
else
  echo "FAIL: a deck and an output folder with spaces in their paths"
  fails=$((fails + 1))
fi
exit $fails
