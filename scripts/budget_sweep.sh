#!/usr/bin/env bash
# The tuned cost against the tuning budget: runs the default study (`fuzzysmc benchmark`) at each
# evaluation budget and seed given, and prints one markdown row per budget and seed: every law's
# best cost on the robust tuning set (the objective the tuner minimises; lower is better) and the
# study's wall time. This is how the default budget was chosen (README, "The study"): where the
# costs stop improving across seeds.
#
#   scripts/budget_sweep.sh [BUDGETS] [SEEDS]     e.g. scripts/budget_sweep.sh "100 300 1000 3000" "1 2"
#
# Needs build/fuzzysmc (scripts/setup.sh fuzzysmc) and python3 to read results.json. Writes only
# under a temporary folder, removed at the end.
set -euo pipefail
cd "$(dirname "$0")/.."

budgets=${1:-"100 200 300 600 1000 2000 3000"}
seeds=${2:-"1 2"}
[[ -x build/fuzzysmc ]] || { echo "budget_sweep: build/fuzzysmc is missing (run scripts/setup.sh fuzzysmc)" >&2; exit 2; }
command -v python3 >/dev/null || { echo "budget_sweep: python3 is needed to read results.json" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

header_done=false
for budget in $budgets; do
  for seed in $seeds; do
    out="$work/study-$budget-$seed"
    start=$(date +%s.%N)
    build/fuzzysmc benchmark --quiet --tuning-evals "$budget" --seed "$seed" --out "$out"
    end=$(date +%s.%N)
    python3 - "$out/results.json" "$budget" "$seed" "$start" "$end" "$header_done" <<'EOF'
import json, sys
path, budget, seed, start, end, header_done = sys.argv[1:]
controllers = json.load(open(path))["controllers"]
laws = sorted(controllers)
if header_done != "true":
    print("| budget | seed | " + " | ".join(laws) + " | wall s |")
    print("|---:|---:|" + "---:|" * len(laws) + "---:|")
costs = [controllers[law]["tuning"]["best_cost"] for law in laws]
print(f"| {budget} | {seed} | " + " | ".join(f"{c:.4g}" for c in costs) + f" | {float(end) - float(start):.1f} |")
EOF
    header_done=true
  done
done
