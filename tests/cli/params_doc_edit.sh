#!/usr/bin/env bash
# The docs check catches a hand edit: scripts/check-params-doc.sh passes on a copy of
# docs/params.md and fails (exit 1, "stale") once one line of the copy is changed.
#   usage: params_doc_edit.sh BINARY DOCFILE WORKDIR
set -u
SF=$1; DOC=$2; WORK=$3
CHECK=$(cd "$(dirname "$0")/../../scripts" && pwd)/check-params-doc.sh
rm -rf "$WORK"; mkdir -p "$WORK"
cp "$DOC" "$WORK/params.md"
bash "$CHECK" "$SF" "$WORK/params.md" >"$WORK/clean.log" 2>&1 ||
  { echo "FAIL: the check refuses an unedited copy"; cat "$WORK/clean.log"; exit 1; }
# One line edited by hand: the first table row gets a word more.
row=$(grep -n -m1 '^| `' "$WORK/params.md" | cut -d: -f1)
[ -n "$row" ] || { echo "FAIL: no table row in $DOC"; exit 1; }
sed -i "${row}s/ |\$/ (edited by hand) |/" "$WORK/params.md"
[ "$(diff "$DOC" "$WORK/params.md" | grep -c '^>')" -eq 1 ] || { echo "FAIL: the edit did not change exactly one line"; exit 1; }
bash "$CHECK" "$SF" "$WORK/params.md" >"$WORK/edited.log" 2>&1
rc=$?
[ "$rc" -eq 1 ] || { echo "FAIL: the check exited $rc on an edited copy (expected 1)"; cat "$WORK/edited.log"; exit 1; }
grep -q "stale" "$WORK/edited.log" || { echo "FAIL: no \"stale\" message"; cat "$WORK/edited.log"; exit 1; }
echo "the docs check fails on a hand-edited copy"
