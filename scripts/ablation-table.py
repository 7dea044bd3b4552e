#!/usr/bin/env python3
"""The recipe ablation's table (docs/ABLATIONS.md) from scripts/ablation.sh's runs.

    python3 scripts/ablation-table.py [RUNS_DIR] > docs/ABLATIONS-table.md

Each row pools a variant's 3 seeds × 100 evaluation episodes (the eval.json
files `mvpm eval --json` wrote), mean ± 95 % CI, with `mvpm report --pool`
(the one place the summaries' CI is computed; MVPM_BIN names the binary,
target/release/mvpm by default), beside the seeds' own means, the mean
coverage, and the training wall time per run (metrics.csv's last `wall_s`).
The variants and their settings are scripts/ablation.sh's.
"""
import csv
import json
import os
import pathlib
import re
import subprocess
import sys

mvpm = os.environ.get("MVPM_BIN", "target/release/mvpm")


def pooled(paths):
    """`mvpm report --pool --json` of these evaluation files: one summary row."""
    out = subprocess.run([mvpm, "report", "--json", "--pool", *map(str, paths)],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)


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
    row = pooled(seeds)
    seed_means = [pooled([path])["total_reward_mean"] for path in seeds]
    walls = [float(list(csv.DictReader((p.parent / "metrics.csv").open()))[-1]["wall_s"]) for p in seeds]
    mean, ci = row["total_reward_mean"], row["total_reward_ci95"]
    if sets == "":
        baseline[algo] = mean
    delta = f"{mean - baseline[algo]:+.0f}" if algo in baseline and sets else "—"
    change = sets.replace(" ", ", ") or "the paper's recipe"
    partial = "" if len(seeds) == 3 else f" ({len(seeds)} seeds)"
    print(
        f"| {name} | {algo} | `{change}` | {mean:.0f} ± {ci:.0f}{partial} | "
        f"{' / '.join(f'{m:.0f}' for m in seed_means)} | {row['coverage_rate_mean']:.3f} | {delta} | "
        f"{sum(walls) / len(walls) / 60:.1f} min |"
    )
