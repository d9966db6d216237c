#!/usr/bin/python3
"""gs-render's files of a pipeline run, read back as a viewer would: every picture there, every
SVG well-formed XML with one stroke colour per UAV on the trajectories, flight.mp4 an H.264 video
with the frames its pace asks for (ffprobe counts them), smaller than flight.gif, and encoded
again to the same bytes.

Usage: render_outputs_test.py SOURCE_DIR BIN_DIR PIPELINE_OUT MAP WORK_DIR"""
import csv
import json
import math
import pathlib
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

SOURCE, BIN, OUT = (pathlib.Path(a).resolve() for a in sys.argv[1:4])
MAP = sys.argv[4]
WORK = pathlib.Path(sys.argv[5]).resolve()
PICTURES = OUT / "pictures"
SVG = "{http://www.w3.org/2000/svg}"
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL", what)


def video_frames(duration):
    # The pace of lib/render/flight_video.cpp: the slowest round one keeping the video <= 100 s.
    paces = [1, 2, 5, 10, 15, 20, 30, 60, 120, 180, 300, 600, 1200, 1800, 3600]
    pace = next((p for p in paces if duration / p <= 100), paces[-1])
    return math.ceil(duration / pace * 15) + 1 + 2 * 15


def main() -> int:
    team = json.load(open(OUT / "plan.json"))["team_size"]
    for name in ["map", "sweep", "poses", "trajectories", "trajectories-per-uav", "contamination"]:
        png = PICTURES / f"{name}.png"
        check(png.is_file() and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", f"{png.name} is a PNG")
        if name == "contamination":
            continue
        svg = PICTURES / f"{name}.svg"
        try:
            root = ET.parse(svg).getroot()
        except (OSError, ET.ParseError) as e:
            check(False, f"{svg.name} parses as XML: {e}")
            continue
        check(root.tag == SVG + "svg", f"{svg.name}: root is <svg>")
        check(root.find(SVG + "image") is not None, f"{svg.name}: embeds the map")
        check(len(root.findall(SVG + "text")) > 5, f"{svg.name}: has its title and legend as text")
        if name.startswith("trajectories"):
            lines = root.findall(SVG + "polyline")
            strokes = {p.get("stroke") for p in lines} - {"#ffffff", "#c8c8c8"}
            check(len(lines) >= team, f"{svg.name}: a polyline per UAV ({len(lines)} for {team})")
            check(len(strokes) >= team, f"{svg.name}: a colour per UAV ({len(strokes)} for {team})")

    # The first line is the log's provenance (docs/flight.md), not CSV.
    rows = list(csv.DictReader(line for line in open(OUT / "flight.csv") if not line.startswith("#")))
    times = [float(r["t"]) for r in rows]
    expected = video_frames(max(times) - min(times))
    mp4, gif = PICTURES / "flight.mp4", PICTURES / "flight.gif"
    probe = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                            "stream=codec_name,nb_read_frames,width,height", "-of", "json", str(mp4)],
                           capture_output=True, text=True)
    check(probe.returncode == 0, f"ffprobe opens flight.mp4: {probe.stderr.strip()}")
    if probe.returncode == 0:
        stream = json.loads(probe.stdout)["streams"][0]
        check(stream["codec_name"] == "h264", f"flight.mp4 is H.264 ({stream['codec_name']})")
        check(int(stream["nb_read_frames"]) == expected,
              f"flight.mp4 has {stream['nb_read_frames']} frames, the pace asks for {expected}")
        print(f"flight.mp4: {stream['width']} x {stream['height']}, {stream['nb_read_frames']} frames, "
              f"{mp4.stat().st_size // 1024} KiB; flight.gif {gif.stat().st_size // 1024} KiB")
    check(mp4.stat().st_size < gif.stat().st_size, "flight.mp4 is smaller than flight.gif")

    # The same inputs again, the video alone compared: ffmpeg and x264 must give the same bytes.
    if WORK.exists():
        shutil.rmtree(WORK)
    again = subprocess.run([str(BIN / "gs-render"), "--quiet", "--map", str(SOURCE / "maps" / MAP / "map.json"),
                            "--mission", str(SOURCE / "maps" / MAP / "mission.json"),
                            "--plan", str(OUT / "plan.json"), "--flight-log", str(OUT / "flight.csv"),
                            "--video", "-o", str(WORK)], capture_output=True, text=True)
    check(again.returncode == 0, f"gs-render --video again: {again.stderr.strip()}")
    if again.returncode == 0:
        check((WORK / "flight.mp4").read_bytes() == mp4.read_bytes(), "flight.mp4 encoded again is byte-identical")
        for name in ["trajectories.svg", "trajectories-per-uav.svg"]:
            check((WORK / name).read_bytes() == (PICTURES / name).read_bytes(), f"{name} drawn again is byte-identical")
    print(f"render_outputs_test {MAP}: {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
