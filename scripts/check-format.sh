#!/usr/bin/env bash
# Fails when a tracked C++ file differs from what clang-format (.clang-format at the root) makes of it, or
# has a line wider than the 120 columns clang-format cannot break (string literals, comments). Lists the
# files; `clang-format -i FILE` fixes the first kind. Run by .ci/run; exit 1 on any finding.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format >/dev/null || { echo "check-format: clang-format is not installed (scripts/setup.sh installs it)" >&2; exit 2; }
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h')
# One clang-format process for all files; its warnings name file and line.
mapfile -t unformatted < <(clang-format --dry-run "${files[@]}" 2>&1 | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: warning:.*/\1/p' | sort -u)
# Columns, not bytes: λ is one column and two bytes, a combining dot (θ̇) no column.
wide=$(perl -CSD -ne '(my $l = $_) =~ s/\p{Mn}//g; chomp $l; print "$ARGV:$.: ", length($l), " columns\n" if length($l) > 120; close ARGV if eof' "${files[@]}")
status=0
if [ ${#unformatted[@]} -gt 0 ]; then
  printf 'check-format: not formatted (clang-format -i FILE): %s\n' "${unformatted[@]}" >&2
  status=1
fi
if [ -n "$wide" ]; then
  echo "check-format: lines wider than 120 columns:" >&2
  echo "$wide" >&2
  status=1
fi
[ $status -eq 0 ] && echo "check-format: ${#files[@]} files formatted, no line over 120 columns"
exit $status
