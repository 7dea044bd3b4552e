#!/usr/bin/env bash
# The recipe ablation of issue #24: one lever at a time against the paper's
# recipe, map2 × 6 under the paper-fit profile, 3 seeds, a fixed budget; each
# run's final greedy team evaluated on 100 episodes from one evaluation seed.
# Resumable: finished runs are skipped, stopped ones resume from their
# checkpoints. `scripts/ablation-table.py` turns the results into
# docs/ABLATIONS.md's table.
#
#   scripts/ablation.sh [--mvpm PATH] [--out DIR] [--steps N] [VARIANT ...]
#
# Variants (default: all) are named below; each is an algorithm and the
# `--set` arguments that change the recipe.
set -euo pipefail
cd "$(dirname "$0")/.."

mvpm=target/release/mvpm out=runs/ablation steps=100000 seeds="0 1 2"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --mvpm) mvpm=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    -*) echo "ablation.sh: unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done

# name|algorithm|--set arguments (space-separated)
variants=(
  "paper|qmix|"
  "n-step-3|qmix|train.n_step=3"
  "n-step-5|qmix|train.n_step=5"
  "utd-2x|qmix|train.update_interval=4"
  "lr-linear|qmix|train.lr_finish=0.0001"
  "soft-target|qmix|train.target_tau=0.01"
  "reward-0.1|qmix|train.reward_scale=0.1"
  "eps-15k|qmix|train.epsilon_anneal_steps=15000"
  "mlp-112|qmix|agent.hidden=[112,112]"
  "per|qmix|train.priority_alpha=0.6"
  "keep-best|qmix|train.keep_best=true train.eval_interval=10000"
  "iql-paper|iql|"
  "iql-own-reward|iql|train.agent_rewards=true"
  "kan-paper|kan-mix|"
  "kan-width-14|kan-mix|agent.kan_width=14"
  "kan-lr-linear|kan-mix|train.lr_finish=0.0001"
  "kan-lr-cosine|kan-mix|train.lr_finish=0.0001 train.lr_schedule=cosine"
  "kan-lr-1e-5|kan-mix|train.lr_finish=0.00001"
  "kan-per|kan-mix|train.priority_alpha=0.6"
  "kan-keep-best|kan-mix|train.keep_best=true train.eval_interval=10000"
  "kan-grid-3|kan-mix|agent.kan_grid_size=3"
  "kan-grid-10|kan-mix|agent.kan_grid_size=10"
)
# Every run: the quick preset's batch, replay and evaluation, scaled to the budget.
# A variant's own setting of one of these keys replaces it.
common=(
  "train.env_steps=$steps" train.n_envs=8 train.buffer_transitions=40000
  "train.epsilon_anneal_steps=$((steps * 2 / 5))" train.eval_interval=20000
  train.eval_episodes=4 train.checkpoint_interval=20000
)
# Every experiment's evaluation seed and episodes, as the binary decides them.
. scripts/lib.sh
eval_seed=$(spec_field spec.eval_seed "$mvpm" map2 --agents 6 --profile paper-fit)
eval_episodes=$(spec_field spec.eval_episodes "$mvpm" map2 --agents 6 --profile paper-fit)

wanted=("$@")
for entry in "${variants[@]}"; do
  IFS='|' read -r name algo sets <<<"$entry"
  if [[ ${#wanted[@]} -gt 0 && ! " ${wanted[*]} " =~ " $name " ]]; then continue; fi
  for seed in $seeds; do
    dir="$out/$name/s$seed"
    if [[ ! -f "$dir/eval.json" ]]; then
      args=(train --algo "$algo" --map map2 --agents 6 --config configs/paper-fit.toml
            --seed "$seed" --out "$dir" --drop-final-replay)
      for s in "${common[@]}"; do
        [[ " $sets " == *" ${s%%=*}="* ]] || args+=(--set "$s")
      done
      for s in $sets; do args+=(--set "$s"); done
      if [[ -f "$dir/DONE" ]]; then :
      elif [[ -d "$dir/checkpoints" ]]; then "$mvpm" "${args[@]}" --resume
      else mkdir -p "$out/$name"; "$mvpm" "${args[@]}"
      fi
      "$mvpm" eval --checkpoint "$dir" --map map2 --agents 6 --algo "$algo" \
        --config configs/paper-fit.toml --episodes "$eval_episodes" --seed "$eval_seed" --json \
        >"$dir/eval.json.part"
      mv "$dir/eval.json.part" "$dir/eval.json"
      echo "ablation: $name seed $seed done" >&2
    fi
  done
done
