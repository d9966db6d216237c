#!/usr/bin/python3
"""Same inputs, same bytes: the corridor chain run three times, in three folders, with
--threads 1, 2 and 2 again for the tools that take --threads (gs-cover, gs-assign, gs-verify); every output
of every stage (JSON, GeoTIFF, flight log CSV, PNG and SVG pictures, the HTML report) must be byte-identical across the
runs. Each run feeds its own earlier outputs to its later stages, so a difference anywhere shows.

Usage: determinism_test.py SOURCE_DIR BIN_DIR WORK_DIR"""
import pathlib
import shutil
import subprocess
import sys

SOURCE, BIN, WORK = (pathlib.Path(a).resolve() for a in sys.argv[1:4])
MAP = str(SOURCE / "maps" / "corridor" / "map.json")
MISSION = str(SOURCE / "maps" / "corridor" / "mission.json")
THREADED = {"gs-cover", "gs-assign", "gs-verify"}


def chain(out: pathlib.Path, threads: int) -> None:
    out.mkdir(parents=True)
    steps = [
        ["gs-polygonize", MAP, "-o", "polygon.json", "--free-space", "free.tif"],
        ["gs-simplify", "polygon.json", "--mission", MISSION, "-o", "simple.json"],
        ["gs-sweep", "simple.json", "--mission", MISSION, "-o", "sweep.json"],
        ["gs-cover", "sweep.json", "--map", MAP, "-o", "poses.json", "--coverage", "coverage.tif"],
        ["gs-assign", "poses.json", "--map", MAP, "-o", "plan.json"],
        ["gs-fly", "plan.json", "--map", MAP, "-o", "flight.json", "--log", "flight.csv"],
        ["gs-verify", "flight.csv", "--map", MAP, "-o", "verify.json"],
        ["gs-verify", "plan.json", "--map", MAP, "-o", "verify-plan.json"],
        ["gs-export", "--map", MAP, "--polygon", "polygon.json", "--simple", "simple.json", "--sweep", "sweep.json",
         "--poses", "poses.json", "--plan", "plan.json", "--geojson", "gis", "--missions", "missions",
         "-o", "corridor.gpkg"],
        # The GIF animation and the video are left out: either alone would take longer than everything
        # else here. render_outputs_test.py encodes the pipeline's flight.mp4 again and compares bytes.
        ["gs-render", "--map", MAP, "--polygon", "polygon.json", "--simple", "simple.json", "--sweep", "sweep.json",
         "--poses", "poses.json", "--plan", "plan.json", "--flight-log", "flight.csv", "-o", "pictures"],
        ["gs-render", "--map", MAP, "--polygon", "polygon.json", "--simple", "simple.json", "--sweep", "sweep.json",
         "--plan", "plan.json", "--flight-log", "flight.csv", "--flight", "flight.json", "--html", "report.html"],
    ]
    for tool, *args in steps:
        if tool in THREADED:
            args += ["--threads", str(threads)]
        proc = subprocess.run([str(BIN / tool), "--quiet"] + args, cwd=out, capture_output=True, text=True)
        if proc.returncode != 0:
            raise SystemExit(f"{tool} in {out.name} exited {proc.returncode}: {proc.stderr.strip()}")


def main() -> int:
    if WORK.exists():
        shutil.rmtree(WORK)
    runs = {"threads-1": 1, "threads-2": 2, "threads-2-again": 2}
    for name, threads in runs.items():
        chain(WORK / name, threads)
    first, *others = runs
    reference = {str(p.relative_to(WORK / first)): p.read_bytes()
                 for p in sorted((WORK / first).rglob("*")) if p.is_file()}
    failures = 0
    for other in others:
        have = {str(p.relative_to(WORK / other)): p.read_bytes()
                for p in sorted((WORK / other).rglob("*")) if p.is_file()}
        for name in sorted(set(reference) | set(have)):
            if reference.get(name) != have.get(name):
                failures += 1
                print(f"FAIL {name}: {first} and {other} differ")
    print(f"determinism_test: {len(reference)} files compared across {len(runs)} runs, {failures} differences")
    return 1 if failures or len(reference) < 15 else 0


if __name__ == "__main__":
    sys.exit(main())
