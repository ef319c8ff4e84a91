#!/usr/bin/env sh
# expect_failure.sh PATTERN COMMAND...: passes when COMMAND exits non-zero
# and its output (stdout and stderr) contains PATTERN.
pattern=$1
shift
output=$("$@" 2>&1)
rc=$?
printf '%s\n' "$output"
if [ "$rc" -eq 0 ]; then echo "expect_failure: '$*' exited 0"; exit 1; fi
if ! printf '%s' "$output" | grep -qF -- "$pattern"; then echo "expect_failure: output lacks '$pattern'"; exit 1; fi
echo "expect_failure: exit $rc with '$pattern' as expected"
