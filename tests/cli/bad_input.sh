#!/usr/bin/env bash
# Bad and hostile input gets one clear line on stderr ("stylefocus: error: ..." naming the file,
# line, option or field), a non-zero exit (never a signal, never a hang), and leaves nothing
# behind: no output, no temporary file, and an existing output untouched.
#
# usage: bad_input.sh STYLEFOCUS DATA_DIR WORK_DIR
#
# The cases live in tests/cli/bad_cases/*.sh, sourced here. Each calls
#   bad NAME EXPECT [--within SECONDS] -- SUBCOMMAND ARGS...
# where EXPECT is a fixed substring the error line must hold, and the ARGS may use
#   $DATA  tests/data (the committed corpus is $DATA/bad)
#   $GEN   a folder of generated hostile files (large, binary, FIFOs), made by the case files
#   $OUT   an empty folder, except for $OUT/existing.png, where outputs must not appear;
#          name $OUT/existing.png as an output to check that a failed run keeps it intact.
# A case file may also define more checks of its own; they report through pass / fail_case.
set -u
SF=$1; DATA=$2; WORK=$3
HERE=$(cd "$(dirname "$0")" && pwd)
rm -rf "$WORK"; mkdir -p "$WORK/gen"
GEN=$WORK/gen
export STYLEFOCUS_CACHE=off
npass=0; nfail=0; failures=()
pass() { npass=$((npass+1)); echo "ok   $1"; }
fail_case() { nfail=$((nfail+1)); failures+=("$1"); echo "FAIL $1: $2"; }

SENTINEL_SUM=""
bad() {  # bad NAME EXPECT [--within S] -- ARGS...
  local name=$1 expect=$2 within=30; shift 2
  if [ "${1:-}" = "--within" ]; then within=$2; shift 2; fi
  [ "${1:-}" = "--" ] && shift
  OUT=$WORK/cases/$name
  rm -rf "$OUT"; mkdir -p "$OUT"
  # A tiny valid PNG as the existing output a failed run must keep.
  printf '\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\0\1\0\0\0\1\x08\0\0\0\0\x3a\x7e\x9b\x55\0\0\0\nIDATx\x9cc\0\1\0\0\5\0\1\x0d\x0a\x2d\xb4\0\0\0\0IEND\xaeB`\x82' >"$OUT/existing.png"
  local sum; sum=$(md5sum <"$OUT/existing.png")
  # $OUT, $DATA and $GEN in single-quoted arguments are replaced now that $OUT is this case's folder.
  local args=() a
  for a in "$@"; do a=${a//\$OUT/$OUT}; a=${a//\$DATA/$DATA}; a=${a//\$GEN/$GEN}; args+=("$a"); done
  local errf=$WORK/cases/$name.err
  timeout -k 2 "$within" "$SF" "${args[@]}" </dev/null >/dev/null 2>"$errf"
  local rc=$?
  local problems=""
  if [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ]; then problems+=" did not finish within ${within} s (hang);"
  elif [ "$rc" -ge 128 ]; then problems+=" killed by signal $((rc-128));"
  elif [ "$rc" -eq 0 ]; then problems+=" exit code 0;"; fi
  local lines; lines=$(wc -l <"$errf")
  [ "$lines" -eq 1 ] || problems+=" stderr has $lines lines;"
  head -1 "$errf" | grep -q "^stylefocus: error: " || problems+=" no 'stylefocus: error:' prefix;"
  grep -qF -- "$expect" "$errf" || problems+=" message lacks '$expect';"
  local left; left=$(cd "$OUT" && find . -mindepth 1 ! -name existing.png | sed 's|^\./||' | tr '\n' ' ')
  [ -z "$left" ] || problems+=" left behind: $left;"
  [ "$(md5sum <"$OUT/existing.png" 2>/dev/null)" = "$sum" ] || problems+=" the existing output was changed;"
  if [ -z "$problems" ]; then pass "$name: $(head -c 300 "$errf")"
  else fail_case "$name" "$problems stderr: $(head -c 600 "$errf" | tr '\n' '|')"; fi
}

for f in "$HERE"/bad_cases/*.sh; do
  # shellcheck source=/dev/null
  source "$f"
done

echo "$npass passed, $nfail failed"
[ "$nfail" -eq 0 ] || { printf 'failed: %s\n' "${failures[@]}"; exit 1; }
