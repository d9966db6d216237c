#!/usr/bin/env bash
# Real elevation data as users bring it, one map directory per case, each with its expected
# outcome (issue: nodata, units, CRS). From a KIND map of gs-make-terrain at RESOLUTION m per
# cell, gs-make-dsm-case writes a GeoTIFF DSM that carries its own cell size, origin and CRS, the
# mission staying in metres:
#   nodata      EPSG:32632, a corner clipped to NoData: EXPECT=verified: planned, certified and
#               verified, the no-data cells counted and kept out of the free space; EXPECT=violated
#               (at 2 m per cell, where gs-cover's poses do not yet hold a closed barrier): the plan
#               is not certified, the replay fails it, and the make fails after it has written
#               verify.json, the pictures and the export (the evidence stays);
#   geographic  EPSG:4326: refused by the first stage with the exact line that names the fix;
#   palette     colour indices: refused with the exact line.
# Usage: real_dsm_test.sh SOURCE_DIR BIN_DIR WORK_DIR KIND RESOLUTION SEED EXPECT
set -euo pipefail
src=$1 bin=$2 work=$3 kind=$4 res=$5 seed=$6 expect=$7
cd "$src"
rm -rf "$work" && mkdir -p "$work"
"$bin/gs-make-terrain" "$kind" "$seed" "$work/source" "$res"

# nodata: the whole chain on a GeoTIFF DSM with a NoData corner.
"$bin/gs-make-dsm-case" nodata "$work/source" "$work/nodata"
status=0
make -s -f Makefile.pipeline MAP="$work/nodata" OUT="$work/out-nodata" BIN="$bin" GS=--quiet || status=$?
case $expect in
  verified) [ $status = 0 ] ;;
  violated) [ $status != 0 ] && [ -f "$work/out-nodata/pictures/.done" ] && [ -f "$work/out-nodata/nodata.gpkg" ] ;;
esac
/usr/bin/python3 - "$work/out-nodata" "$expect" <<'PY'
import json, sys, pathlib
out = pathlib.Path(sys.argv[1])
expect = sys.argv[2]
polygon = json.loads((out / "polygon.json").read_text())
verify = json.loads((out / "verify.json").read_text())
certificate = json.loads((out / "certificate.json").read_text())
no_data = polygon["stats"]["no_data_cells"]
assert no_data >= 100, f"no_data_cells {no_data}: the clipped corner was not read as no data"
assert polygon["parameters"]["crs"] == "EPSG:32632", polygon["parameters"]["crs"]
if expect == "verified":
    assert certificate["certificate"], "the DSM's plan is not certified"
    assert verify["guarantee"], "the DSM's plan does not verify"
else:
    # Never a silently unsafe plan: what the replay fails, the certificate did not pass.
    assert not verify["guarantee"], "expected the replay to fail this plan"
    assert not certificate["certificate"], "a plan the replay fails was certified"
print(f"real_dsm_test: nodata: {no_data} no-data cells, {certificate['certified']} of "
      f"{certificate['transitions']} transitions certified (certificate {certificate['certificate']}), "
      f"guarantee {'verified' if verify['guarantee'] else 'violated'}, as expected")
PY
/usr/bin/python3 scripts/validate-json "$work/nodata/map.json" "$work/out-nodata"/*.json

# geographic and palette: one exact line from the first stage, no output.
expect_refusal() {
  local case=$1 expected=$2
  "$bin/gs-make-dsm-case" "$case" "$work/source" "$work/$case"
  if "$bin/gs-polygonize" "$work/$case/map.json" -o "$work/$case/polygon.json" 2> "$work/$case.err"; then
    echo "real_dsm_test: $case: accepted, expected a refusal" >&2; exit 1
  fi
  local got
  got=$(sed "s#$work/##g" "$work/$case.err")
  if [ "$got" != "$expected" ]; then
    printf 'real_dsm_test: %s: expected\n  %s\ngot\n  %s\n' "$case" "$expected" "$got" >&2; exit 1
  fi
  [ ! -e "$work/$case/polygon.json" ]
  echo "real_dsm_test: $case: refused: $got"
}
expect_refusal geographic "gs-polygonize: error: geographic/elevation.tif: CRS EPSG:4326 (WGS 84) is geographic (degrees); reproject it to a projected CRS in metres, e.g. gdalwarp -t_srs EPSG:32632 geographic/elevation.tif geographic/elevation-utm.tif"
expect_refusal palette "gs-polygonize: error: palette/elevation.tif: band 1 is a colour palette (its values are colour indices, not heights); give the heights as a grey raster"
