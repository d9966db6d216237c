#!/usr/bin/env bash
# parallel_test.sh SOURCE_DIR BIN_DIR WORK_DIR MAP BUDGET: runs Makefile.pipeline on maps/MAP with its
# split events in parallel (SCHEDULE=parallel, PARALLEL_BUDGET=BUDGET, docs/sweep.md) and requires
# what a sequential plan must show: every output valid, every transition certified
# (CERTIFY=require), the flight verified and within the flight limits. Beside the sequential run
# of the same map (WORK_DIR/MAP, the pipeline test's): some steps run several events, there are
# fewer steps, and the mission is shorter.
set -euo pipefail
src=$1 bin=$2 work=$3 map=$4 budget=$5
out=$work/$map-parallel
rm -rf "$out"
cd "$src"
make -s -f Makefile.pipeline MAP=maps/$map OUT="$out" BIN="$bin" GS=--quiet CERTIFY=require \
  SCHEDULE=parallel PARALLEL_BUDGET="$budget"
/usr/bin/python3 scripts/validate-json "$out"/*.json "$out"/report.html
/usr/bin/python3 tests/cli/check_flight_limits.py "$out/flight.json" "$out/flight.csv"
/usr/bin/python3 - "$out" "$work/$map" "$budget" <<'PY'
import json, sys
out, sequential, budget = sys.argv[1], sys.argv[2], float(sys.argv[3])
load = lambda d, f: json.load(open(f"{d}/{f}"))
assert load(out, "verify.json")["guarantee"], "guarantee not held"
sweep, seq_sweep = load(out, "sweep.json"), load(sequential, "sweep.json")
assert sweep["schedule"] == "parallel" and sweep["schedule_budget"] == budget, (sweep["schedule"], sweep["schedule_budget"])
assert sweep["order"] == seq_sweep["order"], "the parallel schedule runs the sequential order's splits"
side_by_side = sum(1 for s in sweep["steps"] if s.get("concurrent"))
assert side_by_side > 0, "no step runs two split events"
assert len(sweep["steps"]) < len(seq_sweep["steps"]), (len(sweep["steps"]), len(seq_sweep["steps"]))
certificate = load(out, "certificate.json")
assert certificate["certified"] == certificate["transitions"], certificate["summary"]
plan, seq_plan = load(out, "plan.json"), load(sequential, "plan.json")
assert plan["planned_mission_time"] < seq_plan["planned_mission_time"], (plan["planned_mission_time"], seq_plan["planned_mission_time"])
print(f"{out}: {len(sweep['steps'])} steps ({side_by_side} with several splits) against {len(seq_sweep['steps'])}, "
      f"{plan['team_size']} UAVs against {seq_plan['team_size']}, mission {plan['planned_mission_time']:.1f} s "
      f"against {seq_plan['planned_mission_time']:.1f} s; {certificate['summary']}")
PY
