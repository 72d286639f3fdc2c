#!/usr/bin/env bash
# The command line's frame (cli/main.cpp builds the options of the named command only): the top-level help
# lists every command with its summary; each command's --help shows its own usage and options, also after a
# top-level flag; a word that names no command is a usage error (exit 64) naming it, with the nearest command
# where one is at most two edits away; no command at all is a usage error;
# --version prints the version. Every command is taken from the top-level help, so a new one is covered.
set -euo pipefail
source "$(dirname "$0")/lib.sh" "$@"
count_failures

run 0 --help
grep -q "^Subcommands:" out.txt || fail "--help lists no commands: $(cat out.txt)"
commands=$(sed -n '/^Subcommands:/,$p' out.txt | awk 'NR > 1 && NF >= 2 { print $1 }')
n=$(echo "$commands" | wc -w)
((n >= 20)) || fail "--help lists $n commands: $commands"
for c in render encode conform play probe; do
  # A here-string, not a pipe: under pipefail, grep -q leaving at its first match can fail echo with SIGPIPE.
  grep -qx "$c" <<<"$commands" || fail "--help does not list $c"
done
for c in $commands; do
  run 0 "$c" --help
  grep -q "^Usage: pvtc $c " out.txt || fail "$c --help: no usage line: $(head -3 out.txt)"
  grep -q "^Options:" out.txt || fail "$c --help: no options: $(head -5 out.txt)"
  # The help of the command, not of the program (which lists every command; no command has one named encode).
  [[ $c == encode ]] || ! grep -q "^  encode  " out.txt || fail "$c --help shows the top-level help"
done
run 0 --version render --help
grep -q "^pvtc [0-9]" out.txt || fail "--version before a command: $(cat out.txt)"

# An option of one command given to another is still an error naming the option.
run 64 info --size 16x16 nothing.pvtc
grep -q -- "--size" err.txt || fail "info --size: $(cat err.txt)"
run 64 rendr file.pvtc
grep -q "'rendr' is not a command; did you mean 'render'?" err.txt || fail "a misspelt command: $(cat err.txt)"
run 64 zzzzzz
grep -q "'zzzzzz' is not a command (" err.txt || fail "a word far from every command: $(cat err.txt)"
run 0 --help rendr
run 64
grep -qi "subcommand is required" err.txt || fail "no command: $(cat err.txt)"
run 0 --version
grep -q "^pvtc [0-9]" out.txt || fail "--version: $(cat out.txt)"
finish
echo "help: all checks passed"
