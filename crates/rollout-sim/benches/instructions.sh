#!/usr/bin/env bash
# Instructions per derivative evaluation of the default scenario (recorder off), in both
# integration modes, counted by callgrind on the release `instructions` bench binary.
#
# Usage: crates/rollout-sim/benches/instructions.sh [reference|fast ...]
#   (default: both modes). Needs valgrind. Set KEEP=DIR to keep the callgrind.out files there
#   for `callgrind_annotate`. Instruction counts are deterministic for a given build and do not
#   depend on the machine's load; they do depend on the compiler, so quote the toolchain.
set -euo pipefail
cd "$(dirname "$0")/../../.."

command -v valgrind >/dev/null || { echo "valgrind not found (apt-get install valgrind)" >&2; exit 1; }
modes=("$@")
[ ${#modes[@]} -eq 0 ] && modes=(reference fast)

bin=$(cargo bench -p rollout-sim --bench instructions --no-run --message-format=json 2>/dev/null \
  | sed -n 's/.*"executable":"\([^"]*\)".*/\1/p' | tail -n 1)
[ -x "$bin" ] || { echo "could not build the instructions bench" >&2; exit 1; }

out_dir=${KEEP:-$(mktemp -d)}
mkdir -p "$out_dir"
echo "commit $(git rev-parse --short=12 HEAD 2>/dev/null || echo unknown)$(git diff --quiet 2>/dev/null || echo ' (dirty)'), $(rustc --version)"
for mode in "${modes[@]}"; do
  evals=$("$bin" "$mode" --count | sed -n 's/^evaluations \([0-9]*\).*/\1/p')
  file="$out_dir/callgrind.out.$mode"
  valgrind --tool=callgrind --toggle-collect='*instructions_measured_run*' \
    --callgrind-out-file="$file" "$bin" "$mode" >/dev/null 2>"$out_dir/valgrind.$mode.log"
  ir=$(sed -n 's/^summary: \([0-9]*\).*/\1/p' "$file")
  awk -v m="$mode" -v ir="$ir" -v ev="$evals" 'BEGIN {
    printf "%-9s %14.0f instructions  %8.0f evaluations  %8.0f instructions per evaluation\n", m, ir, ev, ir / ev }'
done
[ -n "${KEEP:-}" ] || rm -rf "$out_dir"
