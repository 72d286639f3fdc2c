#!/usr/bin/env bash
# ctest-labels: conformance
# `pvtc conform --shard K/N` (docs/conformance.md, "Sharding"): over N shards every case of the full suite
# is listed exactly once, also after --filter; bad K/N exit 64. Then the CTest registration itself: the
# conform-full tests' own command lines (read from `ctest -N -V`), run with --list, add up to the suite's
# --list, each case once per driver. Usage: conform_shards.sh PATH/TO/pvtc; CTest sets PVTC_CTEST_DIR (the
# build tree) and PVTC_CONFORM_FULL_SHARDS.
set -u
source "$(dirname "$0")/lib.sh" "$@"
count_failures

run 0 conform --suite full --list
sort out.txt > all.txt
frames=$(grep -c '^frame-[^ ]* *frame ' all.txt)
probes=$(grep -c '^probe-[^ ]* *probe ' all.txt)
((frames >= 200)) || fail "the full suite has $frames frame cases (at least 200)"
((probes == 9)) || fail "the full suite has $probes probe cases"
[[ $(cut -d' ' -f1 all.txt | sort -u | wc -l) == $(wc -l < all.txt) ]] || fail "--list repeats a name"

for n in 1 3 16; do
  : > union.txt
  for ((k = 1; k <= n; k++)); do
    run 0 conform --suite full --list --shard "$k/$n"
    cat out.txt >> union.txt
  done
  sort union.txt | cmp -s - all.txt || fail "the $n shards do not list every case exactly once"
done

# --shard applies after --filter: the shards of a filter add up to the filter.
run 0 conform --suite full --list --filter 'frame-view-*'
sort out.txt > view.txt
: > union.txt
for k in 1 2 3; do run 0 conform --suite full --list --filter 'frame-view-*' --shard "$k/3"; cat out.txt >> union.txt; done
sort union.txt | cmp -s - view.txt || fail "the shards of --filter 'frame-view-*' do not add up to it"

for bad in 0/4 5/4 1/0 x 1/4/2 -1/2; do
  run 64 conform --suite full --list --shard "$bad"
  grep -q -- "--shard" err.txt || fail "--shard '$bad': the error does not name the option: $(cat err.txt)"
done

# The CTest shards: N per driver, their commands' cases (as --list) add up to the suite.
if [[ -n ${PVTC_CTEST_DIR:-} ]]; then
  n=${PVTC_CONFORM_FULL_SHARDS:?}
  ctest --test-dir "$PVTC_CTEST_DIR" -N -V -L conform-full > ctest.txt || fail "ctest -N failed"
  for driver in llvmpipe softpipe; do
    tr -d '"' < ctest.txt | grep -E "Test command: .* conform --suite full --driver $driver --shard [0-9]+/$n " > cmds.txt
    [[ $(wc -l < cmds.txt) == "$n" ]] || fail "$(wc -l < cmds.txt) CTest shards for $driver, expected $n"
    : > union.txt
    while read -r line; do
      k=$(sed -E 's|.*--shard ([0-9]+)/.*|\1|' <<< "$line")
      run 0 conform --suite full --list --shard "$k/$n"
      cat out.txt >> union.txt
    done < cmds.txt
    sort union.txt | cmp -s - all.txt || fail "the CTest shards of $driver do not add up to the suite"
  done
  [[ $(grep -c 'Labels:.*conform-full' ctest.txt) -ge $((2 * n)) ]] || fail "conform-full tests lack their label"
fi

finish
