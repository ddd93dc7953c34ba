#!/usr/bin/env bash
# docs/params.md is generated from the one declaration table: fail when DOCFILE is not exactly
# what BINARY prints (a hand edit, or a parameter changed without regenerating the page).
#   usage: scripts/check-params-doc.sh BINARY DOCFILE
set -uo pipefail
[ $# -eq 2 ] || { echo "usage: check-params-doc.sh BINARY DOCFILE" >&2; exit 2; }
bin=$1 doc=$2
[ -f "$doc" ] || { echo "check-params-doc: $doc does not exist"; exit 2; }
expected=$(mktemp) || exit 2
trap 'rm -f "$expected"' EXIT
"$bin" params --markdown >"$expected" || { echo "check-params-doc: $bin params --markdown failed"; exit 2; }
if diff -u "$doc" "$expected"; then
  echo "$doc is current"
else
  echo "$doc is stale: run build/bin/stylefocus params --markdown > docs/params.md"
  exit 1
fi
