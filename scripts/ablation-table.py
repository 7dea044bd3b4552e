#!/usr/bin/env python3
"""The recipe ablation's table (docs/ABLATIONS.md) from scripts/ablation.sh's runs.

    python3 scripts/ablation-table.py [RUNS_DIR] > docs/ABLATIONS-table.md

Each row pools a variant's 3 seeds × 100 evaluation episodes (the eval.json
files `mvpm eval --json` wrote: `per_episode` total rewards), mean ± 95 % CI
(normal approximation over the pooled episodes), the seeds' own means, the
mean coverage, and the training wall time per run (metrics.csv's last
`wall_s`). The variants and their settings are scripts/ablation.sh's.
"""
import csv
import json
import math
import pathlib
import re
import sys

runs = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "runs/ablation")
script = (pathlib.Path(__file__).parent / "ablation.sh").read_text()
variants = re.findall(r'^\s+"([^|"]+)\|([^|"]+)\|([^"]*)"', script, re.M)

print("| variant | learner | change | total reward (3 × 100 episodes) | seeds' means | coverage | Δ vs paper recipe | train wall time / run |")
print("| --- | --- | --- | --- | --- | --- | --- | --- |")
baseline = {}
for name, algo, sets in variants:
    seeds = sorted(runs.glob(f"{name}/s*/eval.json"))
    if not seeds:
        continue
    rewards, seed_means, coverage, walls = [], [], [], []
    for path in seeds:
        result = json.loads(path.read_text())
        episodes = [e["total_reward"] for e in result["per_episode"]]
        rewards += episodes
        seed_means.append(sum(episodes) / len(episodes))
        coverage += [e["coverage_rate"] for e in result["per_episode"]]
        rows = list(csv.DictReader((path.parent / "metrics.csv").open()))
        walls.append(float(rows[-1]["wall_s"]))
    n = len(rewards)
    mean = sum(rewards) / n
    sd = math.sqrt(sum((r - mean) ** 2 for r in rewards) / (n - 1)) if n > 1 else 0.0
    ci = 1.96 * sd / math.sqrt(n)
    if sets == "":
        baseline[algo] = mean
    delta = f"{mean - baseline[algo]:+.0f}" if algo in baseline and sets else "—"
    change = sets.replace(" ", ", ") or "the paper's recipe"
    partial = "" if len(seeds) == 3 else f" ({len(seeds)} seeds)"
    print(
        f"| {name} | {algo} | `{change}` | {mean:.0f} ± {ci:.0f}{partial} | "
        f"{' / '.join(f'{m:.0f}' for m in seed_means)} | {sum(coverage) / len(coverage):.3f} | {delta} | "
        f"{sum(walls) / len(walls) / 60:.1f} min |"
    )
