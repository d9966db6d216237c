#!/usr/bin/env bash
# missing_uav_test.sh SOURCE_DIR BIN_DIR PIPELINE_DIR WORK_DIR MAP: the certified plan the pipeline
# test made for maps/MAP with one UAV taken out. Both checks must still fail such a plan: gs-certify
# (a transition, or the discrete plan itself, leaks) and gs-verify (contamination at the end).
set -euo pipefail
src=$1 bin=$2 pipeline=$3 work=$4 map=$5
plan=$pipeline/$map/plan.json
[ -f "$plan" ] || { echo "missing_uav_test: no $plan (the pipeline test makes it)" >&2; exit 1; }
out=$work/$map
rm -rf "$out"
mkdir -p "$out"
cd "$src"
/usr/bin/python3 - "$plan" "$out/short.json" <<'PY'
import json, sys
plan = json.load(open(sys.argv[1]))
assert plan["certificate"]["certified"] == plan["certificate"]["transitions"], "the plan is not certified"
del plan["uavs"][1]
plan["team_size"] -= 1
del plan["certificate"]
json.dump(plan, open(sys.argv[2], "w"))
PY
for tool in gs-certify gs-verify; do
  if "$bin/$tool" --quiet "$out/short.json" --map maps/$map/map.json -o "$out/$tool.json" 2> "$out/$tool.err"; then
    echo "missing_uav_test: $tool accepts the plan without UAV 1" >&2
    exit 1
  fi
  echo "$tool: $(cat "$out/$tool.err")"
done
