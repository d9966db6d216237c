#!/usr/bin/env bash
# variants_test.sh SOURCE_DIR BIN_DIR PIPELINE_DIR WORK_DIR MAP [VARIANT...]: the plan the pipeline test made
# (PIPELINE_DIR/MAP/plan.json) for maps/MAP,
# flown again at other speeds and accelerations (max_speed 0.25, 0.5 and 2 m/s; max_acceleration 0.5
# and 4 m/s²), each flight verified by gs-verify and checked to keep the execution protocol's
# tolerance (docs/certificate.md) and the speed and acceleration limits within gs-fly's stated
# tolerances (check_flight_limits.py): a certified plan keeps the guarantee whatever the timing.
# VARIANT: gs-fly options, one word each ("--max-speed=0.5"); default: the five above.
set -euo pipefail
src=$1 bin=$2 pipeline=$3 work=$4 map=$5
shift 5
variants=("$@")
((${#variants[@]})) || variants=("--max-speed 0.25" "--max-speed 0.5" "--max-speed 2" "--max-acceleration 0.5" "--max-acceleration 4")
plan=$pipeline/$map/plan.json
[ -f "$plan" ] || { echo "variants_test: no $plan (the pipeline test makes it)" >&2; exit 1; }
out=$work/$map
map_json=maps/$map/map.json
rm -rf "$out"
mkdir -p "$out"
cd "$src"
for variant in "${variants[@]}"; do
  variant=${variant/=/ }
  name=$(echo "$variant" | tr -d ' -')
  # shellcheck disable=SC2086
  "$bin/gs-fly" --quiet "$plan" --map "$map_json" $variant -o "$out/$name.json" --log "$out/$name.csv"
  "$bin/gs-verify" --quiet "$out/$name.csv" --map "$map_json" -o "$out/$name-verify.json"
  /usr/bin/python3 tests/cli/check_flight_limits.py "$out/$name.json" "$out/$name.csv"
  /usr/bin/python3 - "$out/$name.json" "$plan" "$variant" <<'PY'
import json, sys
flight, plan, variant = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), sys.argv[3]
tolerance = plan["certificate"]["tolerance"]
deviation = flight["max_reference_deviation"]
print(f"{variant}: mission {flight['mission_time']:.0f} s, largest deviation {deviation:.3f} m (tolerance {tolerance} m)")
assert deviation <= tolerance, f"{variant}: a UAV strayed {deviation} m from its reference, beyond {tolerance} m"
PY
done
