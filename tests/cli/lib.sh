# Shared by the end-to-end scripts (sourced as: source "$(dirname "$0")/lib.sh" "$@"). Resolves the pvtc
# binary given as the first argument, runs the script in a fresh directory removed on exit, and offers the
# checks. The script chooses its shell options (set -e or not) before sourcing.
pvtc=$(realpath "${1:?usage: $(basename "$0") PATH/TO/pvtc}")
[[ -x $pvtc ]] || { echo "FAIL: $pvtc is not an executable" >&2; exit 1; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"

# require_tools TOOL...: fails (never skips) naming what is missing; scripts/packages.txt installs them.
require_tools() {
  local t
  for t; do command -v "$t" > /dev/null || { echo "FAIL: $t is missing (scripts/packages.txt installs it)" >&2; exit 1; }; done
}

# By default the first failure ends the test. count_failures switches to reporting every failure, with
# finish at the end giving the verdict.
fail() { echo "FAIL: $*" >&2; exit 1; }
count_failures() {
  failures=0
  fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
}
finish() { ((${failures:-0} == 0)) || { echo "${failures} failure(s)"; exit 1; }; }

# expect_status WANT command...: runs the command, output in out.txt / err.txt, and requires its status.
expect_status() {
  local want=$1 opts=$- got; shift
  set +e; "$@" > out.txt 2> err.txt; got=$?; [[ $opts == *e* ]] && set -e
  [[ $got == "$want" ]] || { cat out.txt err.txt >&2; fail "'$*' exited $got, expected $want"; }
}
# run WANT ARGS...: expect_status for pvtc ARGS.
run() { local want=$1; shift; expect_status "$want" "$pvtc" "$@"; }
