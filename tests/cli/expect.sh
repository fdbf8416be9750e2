#!/usr/bin/env bash
# expect.sh CODE PATTERN COMMAND...: runs COMMAND, passes when it exits with CODE and its
# output (stdout and stderr) contains PATTERN as a fixed string; a PATTERN of the form
# '!TEXT' passes when the output does not contain TEXT.
# A trailing --print-report makes it print the --report file's contents into the output.
set -u
code=$1 pattern=$2; shift 2
args=() print_report=""
prev=""
for a in "$@"; do
  if [ "$a" = "--print-report" ]; then print_report=1; continue; fi
  [ "$prev" = "--report" ] && report_file=$a
  args+=("$a"); prev=$a
done
out=$("${args[@]}" 2>&1); rc=$?
[ -n "$print_report" ] && [ -f "${report_file:-}" ] && out+=$'\n'$(cat "$report_file")
if [ "$rc" -ne "$code" ]; then
  printf 'expected exit %s, got %s\n--- output ---\n%s\n' "$code" "$rc" "$out"; exit 1
fi
if [ "${pattern#!}" != "$pattern" ]; then
  if grep -qF -- "${pattern#!}" <<<"$out"; then
    printf 'output contains what it must not: %s\n--- output ---\n%s\n' "${pattern#!}" "$out"; exit 1
  fi
  echo "ok: exit $rc, output free of: ${pattern#!}"
  exit 0
fi
if ! grep -qF -- "$pattern" <<<"$out"; then
  printf 'output lacks: %s\n--- output ---\n%s\n' "$pattern" "$out"; exit 1
fi
echo "ok: exit $rc, output contains: $pattern"
