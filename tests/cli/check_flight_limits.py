#!/usr/bin/env python3
"""check_flight_limits.py FLIGHT_JSON [LOG_CSV]: the flown state kept the mission's limits.

flight.json's max_flown_speed and max_flown_acceleration (every physics step, gs-fly) stay within
gs-fly's stated tolerances of the mission's max_speed and max_acceleration (lib/fly/fly.h:
kSpeedTolerance, kAccelerationTolerance; docs/flight.md, "Limits"), and no sample of the flight log
is faster than the summary says.
"""
import csv
import json
import math
import sys

SPEED_TOLERANCE = 0.02         # lib/fly/fly.h: kSpeedTolerance
ACCELERATION_TOLERANCE = 0.15  # lib/fly/fly.h: kAccelerationTolerance

flight = json.load(open(sys.argv[1]))
limits = flight["parameters"]
speed, acceleration = flight["max_flown_speed"], flight["max_flown_acceleration"]
print(f"{sys.argv[1]}: flown at up to {speed:.4f} m/s (limit {limits['max_speed']}), "
      f"{acceleration:.4f} m/s² (limit {limits['max_acceleration']})")
assert speed <= (1 + SPEED_TOLERANCE) * limits["max_speed"], f"flown speed {speed} m/s beyond the limit"
assert acceleration <= (1 + ACCELERATION_TOLERANCE) * limits["max_acceleration"], \
    f"flown acceleration {acceleration} m/s² beyond the limit"
if len(sys.argv) > 2:
    with open(sys.argv[2], newline="") as f:
        first = f.readline()
        if not first.startswith("t,"):  # the provenance line comes first
            first = f.readline()
        header = first.strip().split(",")
        fastest = 0.0
        for row in csv.reader(f):
            r = dict(zip(header, row))
            fastest = max(fastest, math.hypot(float(r["vx"]), float(r["vy"]), float(r["vz"])))
    assert fastest <= speed + 1e-9, f"a logged sample flies at {fastest} m/s, faster than the summary's {speed}"
