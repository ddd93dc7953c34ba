#!/usr/bin/env bash
# `make test-sanitize`: the whole project and its test suite built with AddressSanitizer and
# UndefinedBehaviorSanitizer (SF_SANITIZE=ON, cmake/sanitize.cmake) in build-asan/, then ctest.
# GL tests run on Mesa llvmpipe (EGL headless) like in the normal build; leaks inside Mesa and
# LLVM are suppressed (tests/sanitizer/lsan.supp, each entry says why), ours are not.
#
#   scripts/test-sanitize.sh [build-dir]     (default build-asan)
# Environment: JOBS (2), CC/CXX (gcc by default), CTEST_ARGS (extra ctest flags, e.g. -L cpu).
set -uo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
BUILD=${1:-build-asan}
JOBS=${JOBS:-2}

bash scripts/install-fuzz-deps.sh || exit 1

t0=$(date +%s)
if [[ ! -f $BUILD/build.ninja ]]; then
  cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSF_SANITIZE=ON \
    -DSF_BUILD_BENCH=OFF -DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
    >/dev/null || exit 1
fi
cmake --build "$BUILD" -j "$JOBS" || { echo "test-sanitize: the build failed" >&2; exit 1; }
t1=$(date +%s)

# abort_on_error: a report fails the test at once; detect_leaks: LeakSanitizer on, third-party
# leaks suppressed by name. allocator_may_return_null: an allocation over a limit throws
# std::bad_alloc, as without ASan (the isolated importer's memory limit is tested that way).
# halt_on_error: UBSan stops at its first report (also compiled in with -fno-sanitize-recover).
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:allocator_may_return_null=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=1:verify_asan_link_order=0}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$ROOT/tests/sanitizer/lsan.supp:print_suppressions=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-suppressions=$ROOT/tests/sanitizer/ubsan.supp:print_stacktrace=1:halt_on_error=1}
# Mesa dlcloses its driver at eglTerminate, and LeakSanitizer then reports the driver's
# process-lifetime allocations from an "<unknown module>" that no suppression can name.
# Preloading the driver keeps it mapped, so those frames name swrast_dri.so (suppressed).
dri=$(ls /usr/lib/*/dri/swrast_dri.so 2>/dev/null | head -1)
[[ -n $dri ]] && export LD_PRELOAD=${LD_PRELOAD:+$LD_PRELOAD:}$dri

# shellcheck disable=SC2086
ctest --test-dir "$BUILD" --output-on-failure -j "$JOBS" --timeout 1800 ${CTEST_ARGS:-}
rc=$?
t2=$(date +%s)
echo "test-sanitize: build $((t1 - t0)) s, tests $((t2 - t1)) s (-j $JOBS on $(nproc) cores)"
exit $rc
