#!/usr/bin/env bash
# refused_plan_test.sh SOURCE_DIR BIN_DIR PIPELINE_DIR WORK_DIR MAP: the pipeline's run of maps/MAP
# with its plan changed so that the certificate must refuse it (UAV 0 free for one step: nothing
# it sees then counts, docs/certificate.md rule 5). Makefile.pipeline must fly, verify, draw and
# export it all the same (the evidence), then fail `all` with one line naming certificate.json
# (CERTIFY=require, the default); CERTIFY=report accepts it.
set -euo pipefail
src=$1 bin=$2 pipeline=$3 work=$4 map=$5
[ -f "$pipeline/$map/plan.json" ] || { echo "refused_plan_test: no $pipeline/$map/plan.json (the pipeline test makes it)" >&2; exit 1; }
out=$work/$map
rm -rf "$out"
mkdir -p "$work"
cp -a "$pipeline/$map" "$out"
rm -f "$out/certificate.json" "$out/verify.json" "$out/pictures/.done" "$out/report.html" "$out/$map.gpkg"
cd "$src"
# Everything the pipeline made is up to date; the plan is made newer than all of it.
find "$out" -type f -exec touch {} +
sleep 1
/usr/bin/python3 - "$out/plan.json" <<'PY'
import json, sys
plan = json.load(open(sys.argv[1]))
phase = plan["uavs"][0]["phase"]
phase[len(phase) // 2] = -1
json.dump(plan, open(sys.argv[1], "w"))
PY
if make -s -f Makefile.pipeline MAP=maps/$map OUT="$out" BIN="$bin" GS=--quiet 2> "$out/make.err"; then
  echo "refused_plan_test: the make accepted a plan the certificate refuses" >&2
  exit 1
fi
grep -q "^gsearch: error: plan not certified (.*): see $out/certificate.json" "$out/make.err" || {
  echo "refused_plan_test: no error line naming the certificate:" >&2; cat "$out/make.err" >&2; exit 1; }
for f in certificate.json flight.json verify.json pictures/.done report.html "$map.gpkg"; do
  [ -f "$out/$f" ] || { echo "refused_plan_test: $f was not written" >&2; exit 1; }
done
/usr/bin/python3 - "$out/certificate.json" <<'PY'
import json, sys
assert not json.load(open(sys.argv[1]))["certificate"], "certificate.json says certified"
PY
# The replay still verifies this one timing; CERTIFY=report accepts that.
make -s -f Makefile.pipeline MAP=maps/$map OUT="$out" BIN="$bin" GS=--quiet CERTIFY=report > /dev/null
