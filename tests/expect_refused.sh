#!/usr/bin/env bash
# A refusal test: CMD must exit with a failure status (1-125: not success, not
# a crash or a signal) and print (stdout or stderr) text matching PATTERN, an
# extended regular expression matched against the output with its newlines
# turned into spaces. ctest's PASS_REGULAR_EXPRESSION alone ignores the exit
# status, so a program that printed the message and exited 0 would pass.
# Usage: expect_refused.sh PATTERN CMD [ARG...]
set -uo pipefail
pattern=$1
shift
out=$("$@" 2>&1)
rc=$?
printf '%s\n' "$out"
if [ "$rc" -eq 0 ]; then echo "expect_refused: '$*' exited 0; a refusal was expected"; exit 1; fi
if [ "$rc" -gt 125 ]; then echo "expect_refused: '$*' died with status $rc (a crash or a signal, not a refusal)"; exit 1; fi
if ! printf '%s' "$out" | tr '\n' ' ' | grep -Eq -- "$pattern"; then
  echo "expect_refused: the output does not match: $pattern"
  exit 1
fi
echo "expect_refused: refused with status $rc, as expected"
