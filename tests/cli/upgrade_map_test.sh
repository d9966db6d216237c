#!/usr/bin/env bash
# The move to metres: scripts/upgrade-map turns the corridor as it was written in gs-map/1 and
# gs-mission/1 (lengths in cells) into exactly the bundled gs-map/2 and gs-mission/2, the tools
# refuse the old files with the conversion, and gs-params --map-files names map.json's rasters
# wherever they lie (Makefile.pipeline's dependencies).
# Usage: upgrade_map_test.sh SOURCE_DIR BIN_DIR WORK_DIR
set -euo pipefail
src=$1 bin=$2 work=$3
rm -rf "$work" && mkdir -p "$work/corridor"
cp "$src/maps/corridor/elevation.png" "$src/maps/corridor/mask.png" "$work/corridor/"
cat > "$work/corridor/map.json" <<'JSON'
{
  "schema": "gs-map/1",
  "name": "corridor",
  "description": "A C-shaped corridor 10 m wide around a 20 m square block",
  "elevation": {"file": "elevation.png", "scale": 0.01, "offset": -10},
  "resolution": 0.2,
  "origin": [0, 0],
  "geographic_origin": {"lat": 48.0125, "lon": 7.835},
  "classification": {"height_rule": false, "grow": 1, "border": 2},
  "mask": {"file": "mask.png", "wall_threshold": 100, "vegetation": true, "shrub_height": 0.5},
  "start": {"col": 25, "row": 25},
  "mission": "mission.json"
}
JSON
cat > "$work/corridor/mission.json" <<'JSON'
{"schema": "gs-mission/1", "flight_height": 6, "sensor_range": 4.2, "target_height": 0.2, "alpha": 10,
 "epsilon": 4, "min_hole_area": 40, "max_speed": 1.0, "max_acceleration": 1.0, "clearance": 1.0}
JSON
# The old files are refused, each with one line that says how to convert.
if "$bin/gs-polygonize" "$work/corridor/map.json" -o "$work/p.json" 2> "$work/err"; then
  echo "gs-map/1 was accepted" >&2; exit 1
fi
grep -q "gs-map/1 gave classification grow and border in cells" "$work/err"
[ "$(wc -l < "$work/err")" -eq 1 ]

"$src/scripts/upgrade-map" "$work/corridor/map.json" > "$work/log"
cat "$work/log"
/usr/bin/python3 - "$src/maps/corridor" "$work/corridor" <<'PY'
import json, sys, pathlib
bundled, upgraded = map(pathlib.Path, sys.argv[1:3])
for name in ("map.json", "mission.json"):
    a = json.loads((bundled / name).read_text())
    b = json.loads((upgraded / name).read_text())
    assert a == b, f"{name}: upgraded {b} differs from the bundled {a}"
print("upgrade-map: the corridor's gs-map/1 and gs-mission/1 became the bundled files exactly")
PY
# Run again: nothing left to convert.
"$src/scripts/upgrade-map" "$work/corridor/map.json" > "$work/again"
grep -q "already gs-map/2" "$work/again"

# map.json and its rasters, where map.json says they are (Freiburg's lie outside its folder).
"$bin/gs-params" --map-files --map "$src/maps/corridor/map.json" > "$work/files"
diff <(printf '%s\n' "$src/maps/corridor/map.json" "$src/maps/corridor/elevation.png" "$src/maps/corridor/mask.png") "$work/files"
if [ -d "$src/../shared/maps/freiburg" ]; then
  "$bin/gs-params" --map-files --map "$src/maps/freiburg/map.json" | grep -q "shared/maps/freiburg/elevation.tif"
fi
echo "upgrade_map_test: ok"
