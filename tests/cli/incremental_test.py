#!/usr/bin/python3
"""Makefile.pipeline reruns exactly the stages a change reaches.

Usage: incremental_test.py SOURCE_DIR BIN_DIR WORK_DIR

The corridor chain is made once with a copy of its mission file. Then the mission is changed one
way at a time and make is run again; the outputs it rewrote must be exactly those of the first
stage that reads the changed parameter (gs-params names what each stage reads) and of every stage
after it. Touching the mission file, or changing a key no stage reads, must rebuild nothing."""
import json
import pathlib
import shutil
import subprocess
import sys
import time

SOURCE, BIN, WORK = (pathlib.Path(a).resolve() for a in sys.argv[1:4])
STAGES = ["polygonize", "simplify", "sweep", "cover", "assign", "fly", "verify", "render", "export"]
OUTPUTS = {  # what each stage writes, in pipeline order
    "polygonize": ["polygon.json", "free.tif"],
    "simplify": ["simple.json"],
    "sweep": ["sweep.json"],
    "cover": ["poses.json", "coverage.tif"],
    "assign": ["plan.json"],
    "fly": ["flight.json", "flight.csv"],
    "verify": ["verify.json"],
    # The report (gs-render --html) reads the plan and the flight: it reruns with every stage above.
    "render": ["report.html"],
    # gs-export reads the plan and everything before it (not the flight): last in this list, it
    # reruns with every stage above but fly and verify, whose parameters it reads too.
    "export": ["corridor.gpkg", "corridor.schedule.json", "corridor-uav00.plan", "corridor-sweep_lines.geojson"],
}
failures = []


def check(ok: bool, what: str) -> None:
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


def make(out: pathlib.Path, mission: pathlib.Path) -> None:
    cmd = ["make", "-s", "-f", "Makefile.pipeline", "MAP=maps/corridor", f"OUT={out}", f"BIN={BIN}",
           f"MISSION={mission}", "GS=--quiet", str(out / "verify.json"), str(out / "report.html"),
           str(out / "corridor.gpkg")]
    subprocess.run(cmd, cwd=SOURCE, check=True, stdout=subprocess.DEVNULL)


def mtimes(out: pathlib.Path) -> dict:
    return {name: (out / name).stat().st_mtime_ns for stage in STAGES for name in OUTPUTS[stage]}


def reads(stage: str, mission: pathlib.Path) -> dict:
    text = subprocess.run([str(BIN / "gs-params"), stage, "--map", str(SOURCE / "maps/corridor/map.json"),
                           "--mission", str(mission)], check=True, capture_output=True, text=True).stdout
    return json.loads(text)


def main() -> int:
    shutil.rmtree(WORK, ignore_errors=True)
    out = WORK / "out"
    WORK.mkdir(parents=True)
    mission = WORK / "mission.json"
    base = json.loads((SOURCE / "maps/corridor/mission.json").read_text())
    mission.write_text(json.dumps(base, indent=1) + "\n")
    make(out, mission)

    # (what, change to the mission, expected first stage to rerun or None)
    cases = [
        ("touching the mission file", {}, None),
        ("a key no stage reads (description)", {"description": "changed by incremental_test"}, None),
        ("alpha", {"alpha": 12}, "polygonize"),
        ("min_hole_area", {"min_hole_area": 41}, "simplify"),
        ("line_step", {"line_step": 1.9}, "sweep"),
        ("cover_margin", {"cover_margin": 0.6}, "cover"),
        ("max_speed", {"max_speed": 0.9}, "assign"),
    ]
    current = dict(base)
    for what, change, first in cases:
        current.update(change)
        # The first user according to gs-params, so the expectation follows the tools' own
        # statement of what they read.
        if change:
            key = next(iter(change))
            users = [s for s in STAGES if key in reads(s, mission)]
            check(users[:1] == ([first] if first else []),
                  f"{what}: first stage reading it is {users[:1]}, expected {[first] if first else []}")
        before = mtimes(out)
        time.sleep(0.05)  # so that a rewrite shows in the timestamps on any file system
        mission.write_text(json.dumps(current, indent=1) + "\n")
        make(out, mission)
        after = mtimes(out)
        rebuilt = sorted(n for n in before if after[n] != before[n])
        expected = sorted(n for s in (STAGES[STAGES.index(first):] if first else []) for n in OUTPUTS[s])
        check(rebuilt == expected, f"{what}: rebuilt {rebuilt or 'nothing'}" +
              ("" if rebuilt == expected else f", expected {expected or 'nothing'}"))
    print(f"incremental_test: {len(failures)} failures", flush=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
