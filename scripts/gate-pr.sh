#!/usr/bin/env bash
# The gate of a controller change, as a pull request's CI job runs it (reports/ci-example.md calls this file;
# .ci/run runs the example's own line on the default configuration, so the example cannot rot).
#
#   bash scripts/gate-pr.sh CONFIG [BASE_REF]
#
# With BASE_REF (the branch the change goes into, e.g. origin/main): the accepted controller is that commit's
# CONFIG; its metrics become the baseline (`afsmc baseline`, built in build-base/ from a worktree of BASE_REF;
# when BASE_REF is this very commit, ./build is used). Without it, or when CONFIG is new in the change, there is
# no baseline and the gate judges the change on its own checks only (it says so below).
# Then the full gate (certificates, their proof logs re-checked on Arb) on this commit's CONFIG.
# Writes build/gate.xml (JUnit), build/gate.md (summary), build/certificates/, build/baseline.json.
# Exit: the gate's (0 PASS, 1 FAIL or INCONCLUSIVE, 2 bad input, 4 a file that cannot be read); 2 for a BASE_REF
# that is not a commit here, 4 for a CONFIG that does not exist (as afsmc's own i/o errors).
set -euo pipefail
cd "$(dirname "$0")/.."
config="${1:-}"
base="${2:-}"
if [ -z "$config" ]; then
  echo "gate-pr: usage: scripts/gate-pr.sh CONFIG [BASE_REF]" >&2
  exit 2
fi
if [ ! -f "$config" ]; then
  echo "gate-pr: cannot read configuration file $config (create it; configs/default.toml is the documented template)" >&2
  exit 4
fi
[ -x build/bin/afsmc ] || bash scripts/setup.sh

baseline_args=()
if [ -n "$base" ]; then
  if ! base_commit=$(git rev-parse --verify --quiet "$base^{commit}"); then
    echo "gate-pr: BASE_REF $base is not a commit here (fetch it: actions/checkout with fetch-depth: 0)" >&2
    exit 2
  fi
  if [ "$base_commit" = "$(git rev-parse HEAD)" ]; then
    base_tree=.  # the change is the base itself: its build is this one
  else
    base_tree=build-base
    git worktree remove --force "$base_tree" 2>/dev/null || rm -rf "$base_tree"
    git worktree add --force --detach "$base_tree" "$base_commit" >/dev/null
    (cd "$base_tree" && bash scripts/setup.sh)
  fi
  if git cat-file -e "$base_commit:$config" 2>/dev/null; then
    "$base_tree/build/bin/afsmc" baseline --quiet --config "$base_tree/$config" --out build/baseline.json
    baseline_args=(--baseline build/baseline.json)
    echo "gate-pr: baseline from $base ($base_commit): $config as accepted there"
  else
    echo "gate-pr: $config is new in this change: no baseline, the gate judges the change on its own checks"
  fi
else
  echo "gate-pr: no BASE_REF: no baseline, the gate judges the change on its own checks"
fi

build/bin/afsmc gate --quiet --config "$config" "${baseline_args[@]}" --certificates build/certificates \
  --junit build/gate.xml --summary build/gate.md
