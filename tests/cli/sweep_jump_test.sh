#!/usr/bin/env bash
# sweep_jump_test.sh SOURCE_DIR BIN_DIR WORK_DIR: a map on which the lines' family is not
# continuous (gs-make-terrain forest, seed 2, at 1 m per cell, Freiburg's mission: split 115's push
# ends in a 3.16 m jump of the geodesics). gs-sweep used to fail there; it now blends the lines
# across each jump within the line step (docs/sweep.md, "Jumps") and records it in sweep.json. The
# test holds the whole chain to that: the jumps are recorded and schema-valid, the plan made from
# the blended lines is certified for every timing, and its flight verifies by replay.
set -euo pipefail
src=$1 bin=$2 work=$3
cd "$src"
rm -rf "$work" && mkdir -p "$work"
"$bin/gs-make-terrain" forest 2 "$work/map" 1
make -s -f Makefile.pipeline MAP="$work/map" OUT="$work/out" BIN="$bin" GS=--quiet CERTIFY=require \
  "$work/out/sweep.json" "$work/out/certificate.json" "$work/out/verify.json"
/usr/bin/python3 scripts/validate-json "$work"/out/*.json
/usr/bin/python3 - "$work/out" <<'PY'
import json, sys, pathlib
out = pathlib.Path(sys.argv[1])
sweep = json.loads((out / "sweep.json").read_text())
delta = sweep["parameters"]["delta"]
jumps = sweep["jumps"]
assert jumps, "no jump recorded: the map no longer exercises the blend (pick another seed)"
for j in jumps:
    assert j["size"] > delta, j
    assert j["steps"] >= 2, j
certificate = json.loads((out / "certificate.json").read_text())
assert certificate["certificate"], certificate["summary"]
verify = json.loads((out / "verify.json").read_text())
assert verify["guarantee"], "the plan through the blended lines does not verify"
plan = json.loads((out / "plan.json").read_text())
blends = ", ".join("%.2f m in %d steps" % (j["size"], j["steps"]) for j in jumps)
print(f"forest seed 2 at 1 m: {len(jumps)} jumps blended ({blends}); "
      f"team {plan['team_size']}, {certificate['summary']}, guarantee verified")
PY
