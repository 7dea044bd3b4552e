# What the scripts ask the binary instead of spelling it again. Source it:
#   . "$(dirname "$0")/lib.sh"

# spec_field FIELD MVPM EXPERIMENT_ARGS...: one field of
# `mvpm experiment EXPERIMENT_ARGS... --print-spec` (dotted for nested
# ones: name, dir, spec.eval_seed, spec.eval_episodes).
spec_field() {
  local field=$1 bin=$2
  shift 2
  "$bin" experiment "$@" --print-spec | python3 -c '
import json, sys
value = json.load(sys.stdin)
for key in sys.argv[1].split("."):
    value = value[key]
print(value)' "$field"
}

# report_field FIELD MVPM DIR: one field of `mvpm report DIR --json` (a
# list one item a line).
report_field() {
  local field=$1 bin=$2 dir=$3
  "$bin" report "$dir" --json 2>/dev/null | python3 -c '
import json, sys
value = json.load(sys.stdin)[sys.argv[1]]
print("\n".join(map(str, value)) if isinstance(value, list) else value)' "$field"
}
