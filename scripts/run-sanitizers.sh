#!/usr/bin/env bash
# The whole CTest suite built with AddressSanitizer (LeakSanitizer on) and UndefinedBehaviorSanitizer
# (docs/robustness.md). Configures build-asan (benchmarks off), builds, runs ctest without the full
# conformance suite (label conform-full) and the importer mutants (label mutation); extra arguments go to ctest (e.g. -L fault, -R util). Any finding
# aborts the test it happens in, so the suite fails.
# Environment: PVTC_ASAN_BUILD_DIR (default build-asan), PVTC_JOBS.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PVTC_ASAN_BUILD_DIR:-$root/build-asan}
jobs=${PVTC_JOBS:-$(nproc)}
supp="$root/tests/sanitizers/lsan.supp"

# The options hold for the build too: catch_discover_tests runs the test executables at build time.
# Every report also goes to a file under $build/sanitizer-logs: a shell test that expects pvtc to fail
# would otherwise take a sanitizer's abort for the failure it wanted, so any log there fails this script.
logs="$build/sanitizer-logs"
rm -rf "$logs" && mkdir -p "$logs"
common="halt_on_error=1:abort_on_error=1:print_summary=1:log_path=$logs/report"
# intercept_tls_get_addr=0: GCC 12's libsanitizer, which records each dynamic-TLS block from its
# __tls_get_addr interceptor, misreads glibc 2.36's for a module Mesa opens (a block "at 0x116c-0x180000226e")
# and LeakSanitizer's tracer then crashes at exit ("Tracer caught signal 11"). Without the interception the
# blocks are found the way the rest of the heap is (glibc mallocs them and points at them from the thread's
# DTV), and leaks stay checked in every process (docs/robustness.md).
export ASAN_OPTIONS="$common:detect_leaks=1:check_initialization_order=1:strict_init_order=1:intercept_tls_get_addr=0"
export UBSAN_OPTIONS="$common:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$supp:print_suppressions=0"
# The same ccache as the normal build (scripts/setup.sh): paths hashed relative to the checkout.
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=true

if [[ ! -f $build/CMakeCache.txt ]]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPVTC_SANITIZE=ON \
        -DPVTC_BUILD_BENCH=OFF >&2
fi
cmake --build "$build" -j "$jobs" >&2
cd "$build"
status=0
# The full conformance suite (label conform-full, minutes of frames per driver) runs in the normal test stage
# only: under the sanitizers it would take hours and test the same code as the default suite's cases. So do
# the importer mutants (thousands of pvtc processes; the fuzz targets run those readers under the sanitizers).
ctest --output-on-failure -j "$jobs" -LE "conform-full|mutation" "$@" || status=$?
if compgen -G "$logs/report*" >/dev/null; then
  echo "run-sanitizers: sanitizer reports (in $logs):" >&2
  cat "$logs"/report* >&2
  exit 1
fi
exit "$status"
