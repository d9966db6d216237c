#!/usr/bin/env bash
# golden_test.sh SOURCE_DIR BIN_DIR WORK_DIR MAP: runs Makefile.pipeline on maps/MAP up to the
# outputs listed in tests/golden/FILES, validates them against their schemas and compares them
# by meaning with tests/golden/MAP (scripts/update-golden regenerates those).
set -euo pipefail
src=$1 bin=$2 work=$3 map=$4
out=$work/$map
rm -rf "$out"
mkdir -p "$work"
cd "$src"
mapfile -t files < tests/golden/FILES
targets=()
for f in "${files[@]}"; do targets+=("$out/$f"); done
make -s -f Makefile.pipeline MAP=maps/$map OUT="$out" BIN="$bin" GS=--quiet "${targets[@]}"
/usr/bin/python3 scripts/validate-json "${targets[@]}"
if [ -d "tests/golden/$map" ]; then
  /usr/bin/python3 scripts/validate-json tests/golden/$map/*.json
  /usr/bin/python3 scripts/compare-golden "tests/golden/$map" "$out"
fi
