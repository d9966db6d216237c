#!/usr/bin/env bash
# terrains_test.sh SOURCE_DIR BIN_DIR WORK_DIR KIND RESOLUTION SEED...: for each seed, a map that
# gs-make-terrain KIND SEED draws at RESOLUTION m per cell (maps none of the planner's rules were
# tuned on), planned by the whole chain with Freiburg's mission in metres, and checked for what
# must hold on any map:
#   - the chain runs to a plan, a flight and a verdict (a tool may refuse the map with one line);
#   - a plan gs-certify certifies keeps the guarantee: its flight verifies by replay, and so do its
#     flights at half and at double the speed (other timings of the same protocol);
#   - a plan whose flight does not verify was not certified: never a silently unsafe plan;
#   - every JSON output, the certificate's failures included, is valid against its schema;
#   - a seed written SEED+ must be certified (its plan was when the list was last measured,
#     docs/certificate.md: a change that loses one has made the planner's proof weaker there).
# Prints one line per map (team, mission time, certificate, verdicts); docs/RESULTS.md counts them.
set -euo pipefail
src=$1 bin=$2 work=$3 kind=$4 res=$5
shift 5
cd "$src"
failed=0
for seed in "$@"; do
  must_certify=no
  if [[ $seed == *+ ]]; then must_certify=yes; seed=${seed%+}; fi
  name="$kind $seed at $res m"
  map=$work/maps/$kind-$seed
  out=$work/out/$kind-$seed
  rm -rf "$map" "$out" "$out.log"
  mkdir -p "$(dirname "$out")"
  "$bin/gs-make-terrain" "$kind" "$seed" "$map" "$res"
  if ! make -s -f Makefile.pipeline MAP="$map" OUT="$out" BIN="$bin" "$out/plan.json" "$out/flight.json" \
      >"$out.log" 2>&1; then
    # A tool may refuse a map, with one line that says why; anything else is a failure.
    if refusal=$(grep -m1 -E '^gs-[a-z]+: error: ' "$out.log") &&
        ! grep -qE "Assertion|terminate called|Segmentation|Aborted|core dumped|runtime error" "$out.log"; then
      echo "$name: refused: $refusal"
    else
      echo "$name: the chain stopped without a tool's one-line error:" >&2
      tail -5 "$out.log" >&2
      failed=1
    fi
    continue
  fi
  certified=yes
  "$bin/gs-certify" --quiet "$out/plan.json" --map "$map/map.json" -o "$out/certificate.json" || certified=no
  if [ $must_certify = yes ] && [ $certified = no ]; then
    echo "$name: not certified, but it must be (listed as $seed+ in tests/cli/CMakeLists.txt)" >&2
    failed=1
  fi
  verdicts=""
  for speed in 1 0.5 2; do
    if [ $speed = 1 ]; then log=$out/flight.csv; else
      log=$out/speed$speed.csv
      "$bin/gs-fly" --quiet "$out/plan.json" --map "$map/map.json" --max-speed $speed -o "$out/speed$speed.json" --log "$log"
    fi
    if "$bin/gs-verify" --quiet "$log" --map "$map/map.json" -o "$out/verify$speed.json" 2>"$out/verify$speed.err"; then
      verdicts+=" $speed:verified"
    else
      verdicts+=" $speed:VIOLATED"
      if [ $certified = yes ]; then
        echo "$name: certified, but flown at $speed m/s the guarantee is violated: $(cat "$out/verify$speed.err")" >&2
        failed=1
      fi
    fi
    [ $certified = yes ] || break  # an uncertified plan is flown once: it is already refused
  done
  # Every output against its schema, failures (doors) included.
  /usr/bin/python3 scripts/validate-json "$out"/*.json >/dev/null
  /usr/bin/python3 - "$name" "$out" "$certified" "$verdicts" <<'PY'
import json, sys
name, out, certified, verdicts = sys.argv[1:5]
plan = json.load(open(f"{out}/plan.json"))
flight = json.load(open(f"{out}/flight.json"))
c = plan["certificate"]
print(f"{name}: team {plan['team_size']}, mission {flight['mission_time']:.0f} s, certified {certified}: "
      f"{c['certified']} of {c['transitions']} transitions ({c['repaired']} repaired, {c.get('guards', 0)} guards), "
      f"{c['ideal_final_cells']} cells left by the discrete plan;{verdicts}")
PY
done
exit $failed
