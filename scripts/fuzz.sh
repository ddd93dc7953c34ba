#!/usr/bin/env bash
# `make fuzz`: builds the libFuzzer harnesses (fuzz/, clang, ASan+UBSan) in build-fuzz/ and runs
# each for FUZZ_SECONDS, then prints per harness the executions, coverage (cov: edges, ft:
# features), corpus size and what went wrong. Exits non-zero on any crash, timeout, OOM, leak
# or sanitizer report; the inputs that did it are in build-fuzz/artifacts/<harness>/.
#
#   scripts/fuzz.sh                       all harnesses, FUZZ_SECONDS (60) each
#   FUZZ_HARNESSES="fuzz_style fuzz_set" scripts/fuzz.sh
#   scripts/fuzz.sh --minimize fuzz_style build-fuzz/artifacts/fuzz_style/crash-...
#                                         minimises a crashing input into tests/data/fuzz/<harness>/
#
# Environment: FUZZ_SECONDS (60), FUZZ_HARNESSES (all), FUZZ_BUILD_DIR (build-fuzz), FUZZ_JOBS
# (build parallelism, 2), FUZZ_ARGS (extra libFuzzer flags), FUZZ_VERBOSE=1 (keep the
# libraries' stderr in the log; by default -close_fd_mask=2 drops it, sanitizer reports stay).
set -uo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
BUILD=${FUZZ_BUILD_DIR:-build-fuzz}
SECONDS_EACH=${FUZZ_SECONDS:-60}
JOBS=${FUZZ_JOBS:-2}

bash scripts/install-fuzz-deps.sh || exit 1

configure_and_build() {
  if [[ ! -f $BUILD/build.ninja ]]; then
    # Debug keeps assert() (and nlohmann's JSON_ASSERT) on; -O1 and line tables only keep the
    # build quick; _GLIBCXX_ASSERTIONS checks std::vector/string indexing inside capacity too.
    CC=clang CXX=clang++ cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
      -DCMAKE_CXX_FLAGS_DEBUG="-O1 -gline-tables-only -D_GLIBCXX_ASSERTIONS" \
      -DCMAKE_C_FLAGS_DEBUG="-O1 -gline-tables-only" \
      -DSF_FUZZ=ON -DSF_BUILD_TESTS=OFF -DSF_BUILD_BENCH=OFF \
      -DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache >/dev/null || return 1
  fi
  cmake --build "$BUILD" -j "$JOBS" --target fuzzers || return 1
}

all_harnesses() {
  sed -n '/set(SF_FUZZ_HARNESSES/,/)/p' cmake/fuzz-harnesses.cmake | tr -d '()' | tr ' ' '\n' |
    grep '^fuzz_' || true
}

export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:symbolize=1:detect_stack_use_after_return=0}
# Leaks inside third-party libraries (Assimp's importers on malformed files) are listed, with
# the reason, in tests/sanitizer/lsan.supp; ours are findings.
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$ROOT/tests/sanitizer/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export SF_FUZZ_SCRATCH=${SF_FUZZ_SCRATCH:-/dev/shm}
[[ -d $SF_FUZZ_SCRATCH ]] || SF_FUZZ_SCRATCH=${TMPDIR:-/tmp}
export STYLEFOCUS_CACHE=off

if [[ ${1:-} == --minimize ]]; then
  h=$2 crash=$3
  configure_and_build || exit 1
  mkdir -p "tests/data/fuzz/$h"
  out="tests/data/fuzz/$h/$(basename "$crash")"
  "$BUILD/bin/$h" -minimize_crash=1 -max_total_time="${FUZZ_SECONDS:-60}" -timeout=10 \
    -rss_limit_mb=4096 -exact_artifact_path="$out" "$crash" 2>&1 | tail -5
  [[ -f $out ]] || cp "$crash" "$out"
  echo "kept $out ($(stat -c %s "$out") bytes)"
  exit 0
fi

configure_and_build || { echo "fuzz: the build failed" >&2; exit 1; }

harnesses=${FUZZ_HARNESSES:-$(all_harnesses)}
status=0
summary=()
for h in $harnesses; do
  bin=$BUILD/bin/$h
  [[ -x $bin ]] || { echo "fuzz: no $bin" >&2; status=1; continue; }
  corpus=$BUILD/corpus/$h artifacts=$BUILD/artifacts/$h log=$BUILD/logs/$h.log
  mkdir -p "$corpus" "$artifacts" "$(dirname "$log")"
  args=(-max_total_time="$SECONDS_EACH" -timeout=10 -rss_limit_mb=4096 -print_final_stats=1
        -artifact_prefix="$artifacts/")
  [[ ${FUZZ_VERBOSE:-0} == 1 ]] || args+=(-close_fd_mask=2)
  [[ -f fuzz/dicts/$h.dict ]] && args+=(-dict="fuzz/dicts/$h.dict")
  seeds=()
  for d in "fuzz/seeds/$h" "tests/data/fuzz/$h"; do [[ -d $d ]] && seeds+=("$d"); done
  before=$(find "$artifacts" -type f | wc -l)
  echo "== $h: ${SECONDS_EACH}s (log: $log)"
  # shellcheck disable=SC2086
  "$bin" "${args[@]}" ${FUZZ_ARGS:-} "$corpus" "${seeds[@]}" >"$log" 2>&1
  rc=$?
  after=$(find "$artifacts" -type f | wc -l)
  execs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | tail -1 | awk '{print $2}')
  rate=$(grep -o 'exec/s: [0-9]*' "$log" | tail -1 | awk '{print $2}')
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | awk '{print $2}')
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | awk '{print $2}')
  corp=$(grep -o 'corp: [0-9]*/[0-9]*[a-zA-Z]*' "$log" | tail -1 | awk '{print $2}')
  rss=$(grep -o 'stat::peak_rss_mb: *[0-9]*' "$log" | tail -1 | awk '{print $2}')
  what=ok
  if ((rc != 0 || after > before)); then
    status=1
    what=$(grep -m1 -oE 'ERROR: (AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|libFuzzer): [^ ]+( [^ ]+)?|runtime error: .*|property violated: .{0,80}|check failed: .{0,80}|out-of-memory \([^)]*\)|ALARM: working on the last Unit for [0-9]+ seconds' "$log" || echo "exit $rc")
    what="FAILED ($what); input: $(ls -t "$artifacts" | head -1 | sed "s|^|$artifacts/|")"
  fi
  line=$(printf '%-22s execs %-9s exec/s %-6s cov %-6s ft %-7s corpus %-10s rss %sMB  %s' \
    "$h" "${execs:-?}" "${rate:-?}" "${cov:-?}" "${ft:-?}" "${corp:-?}" "${rss:-?}" "$what")
  echo "$line"
  summary+=("$line")
done
echo
echo "== fuzz summary (${SECONDS_EACH}s each)"
printf '%s\n' "${summary[@]}"
if ((status)); then
  echo "fuzz: failures above; reproduce with $BUILD/bin/<harness> <input>, keep with"
  echo "      scripts/fuzz.sh --minimize <harness> <input>  (-> tests/data/fuzz/<harness>/)"
fi
exit $status
