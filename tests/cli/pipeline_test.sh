#!/usr/bin/env bash
# pipeline_test.sh SOURCE_DIR BIN_DIR WORK_DIR MAP [--no-golden]: runs Makefile.pipeline on
# maps/MAP, validates every JSON output (and the data in report.html) against its schema, checks the verdict and compares with
# tests/golden/MAP, and that the plan is certified (--no-golden: Freiburg, whose data is not bundled, has no golden files).
set -euo pipefail
src=$1 bin=$2 work=$3 map=$4 golden=${5:-}
out=$work/$map
rm -rf "$out"
mkdir -p "$work"
cd "$src"
# Every map's plan must be certified for every timing (gs-certify exits 1 otherwise).
make -s -f Makefile.pipeline MAP=maps/$map OUT="$out" BIN="$bin" GS=--quiet CERTIFY=require
/usr/bin/python3 scripts/validate-json "$out"/*.json "$out"/report.html
/usr/bin/python3 - "$out/verify.json" <<'PY'
import json, sys
v = json.load(open(sys.argv[1]))
assert v["guarantee"], "guarantee not held"
PY
/usr/bin/python3 tests/cli/check_flight_limits.py "$out/flight.json" "$out/flight.csv"
# Which rule placed each pose: every pose of every cover records one.
/usr/bin/python3 scripts/pose-rules "$out/poses.json" --sweep "$out/sweep.json"
/usr/bin/python3 - "$out/poses.json" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
covers = [doc["steps"]] + [c["steps"] for c in doc["cover"]["candidates"] if c.get("steps")]
missing = sum(1 for steps in covers for s in steps for p in s["poses"] if "rule" not in p)
assert missing == 0, f"{missing} poses without the rule that placed them"
PY
if [ "$golden" = --no-golden ]; then
  exit 0
elif [ -d "tests/golden/$map" ]; then
  /usr/bin/python3 scripts/validate-json tests/golden/$map/*.json
  /usr/bin/python3 scripts/compare-golden "tests/golden/$map" "$out"
else
  echo "pipeline_test: no tests/golden/$map (run scripts/update-golden)" >&2
  exit 1
fi
