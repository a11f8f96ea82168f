#!/usr/bin/env bash
# Runs tools/firmware-check and holds it to its contract: exit status 0 and a last line of
# exactly "firmware: <N> instructions/sample, text <B> bytes, heap 0, match yes".
# Passes the check's 77 (toolchain missing) through for ctest's SKIP_RETURN_CODE.
set -uo pipefail
check=$1
shift
out=$("$check" "$@")
status=$?
printf '%s\n' "$out"
[ $status -eq 77 ] && exit 77
last=$(printf '%s\n' "$out" | tail -n 1)
if ! [[ $last =~ ^firmware:\ [0-9]+\ instructions/sample,\ text\ [0-9]+\ bytes,\ heap\ 0,\ match\ yes$ ]]; then
  echo "check_last_line: unexpected last line: $last" >&2
  exit 1
fi
if [ $status -ne 0 ]; then
  echo "check_last_line: tools/firmware-check exited with $status" >&2
  exit 1
fi
