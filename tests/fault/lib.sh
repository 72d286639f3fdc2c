# Shared by the fault-injection scripts (sourced). Each script runs in a fresh directory, removed on exit.
set -euo pipefail
pvtc=$(realpath "${1:?usage: SCRIPT PATH/TO/pvtc [PATH/TO/libpvtc_fail_fsync.so [PATH/TO/libpvtc_no_direct_io.so]]}")
shim=${2:+$(realpath "$2")}  # the LD_PRELOAD shim (fail_fsync.c), for the scripts that use it
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

fail() { echo "FAIL: $*" >&2; exit 1; }

# run_status VAR command...: runs the command with stdout/stderr in out.txt/err.txt, its status in VAR.
run_status() {
  local -n _rc=$1; shift
  set +e; "$@" >out.txt 2>err.txt; _rc=$?; set -e
}

# with_file_limit KB command...: the command with RLIMIT_FSIZE at KB KiB and SIGXFSZ ignored (env, since a
# shell cannot change a signal ignored when it started), so a write past the limit fails with EFBIG
# part-way, as one on a full disk fails with ENOSPC (the same code path: a short write, then an error). Kernel-level, so it catches every writer (stdio, OIIO's plugins too).
with_file_limit() {
  local kb=$1; shift
  (ulimit -f "$kb"; exec env --ignore-signal=XFSZ "$@")
}

# dies_at_file_limit KB command...: as with_file_limit, but SIGXFSZ keeps its default action, so the
# process is killed by the kernel inside the write that crosses the limit: a deterministic stand-in for
# a SIGKILL in the middle of writing (no handler, destructor or atexit code runs). No core file.
dies_at_file_limit() {
  local kb=$1; shift
  (ulimit -f "$kb"; ulimit -c 0; exec env --default-signal=XFSZ "$@")
}

# temporaries DIR: the AtomicFile temporaries (".NAME.tmp-*") in DIR, one a line.
temporaries() { find "$1" -maxdepth 1 -name '.*.tmp-*' -printf '%f\n'; }
