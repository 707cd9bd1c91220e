#!/usr/bin/env bash
# Every tool in tools/ answers --help with its usage, exit 0, within seconds,
# and without setting up, configuring or building anything (the build
# directory it is pointed at must not appear).
#   run_tool_help.sh SOURCE_DIR
set -uo pipefail
src=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export ROTORSHIP_BUILD_DIR=$work/no-build
fail=0 n=0
for tool in "$src"/tools/*; do
  [ -f "$tool" ] && [ -x "$tool" ] || continue
  name=$(basename "$tool")
  n=$((n + 1))
  start=$(date +%s%N)
  out=$(cd "$work" && timeout 20 "$tool" --help 2>&1); rc=$?
  ms=$(( ($(date +%s%N) - start) / 1000000 ))
  if [ $rc -ne 0 ]; then echo "FAIL: tools/$name --help exits $rc"; echo "$out" | tail -5; fail=1; fi
  if [ $ms -gt 10000 ]; then echo "FAIL: tools/$name --help took $ms ms"; fail=1; fi
  if ! echo "$out" | grep -qi "usage\|tools/$name\|$name"; then
    echo "FAIL: tools/$name --help prints no usage:"; echo "$out" | head -5; fail=1
  fi
  if [ -e "$ROTORSHIP_BUILD_DIR" ]; then echo "FAIL: tools/$name --help created $ROTORSHIP_BUILD_DIR"; fail=1; rm -rf "$ROTORSHIP_BUILD_DIR"; fi
  printf 'tools/%-20s rc %d, %d ms\n' "$name" $rc $ms
done
[ $n -ge 10 ] || { echo "FAIL: only $n tools found in $src/tools"; fail=1; }
exit $fail
