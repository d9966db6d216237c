#!/usr/bin/python3
"""The mission report in a real browser: headless Chromium opens OUT/report.html of a pipeline run,
the slider is moved as a user moves it (a drag with the mouse, the arrow, Home and End keys), and at
each position the drawing is checked against the plan and the flight, computed here from plan.json,
flight.csv and flight.json, not from the page's code:

- no script error, console error or failed resource; no request leaves the page (self-contained);
- the frame drawn is the one the slider shows, at the time the frames' even spacing over the
  flight log gives;
- every UAV of the plan is drawn, each where the flight log puts it at that time (within 2 cm),
  and a pixel of its colour is on the canvas there; the number drawn as holding a pose of the
  lines is the plan's count for the step whose line is in place by then;
- Table I has one row per UAV with the distances of flight.json.

Chromium is driven through the DevTools protocol over a pipe (--remote-debugging-pipe), with the
standard library only. Without Chromium (install it with scripts/setup --browser) the test is
skipped (exit 77), unless GS_REQUIRE_BROWSER=1 (scripts/test sets it): then it fails.

Usage: report_browser_test.py OUT_DIR  (a Makefile.pipeline output folder: report.html, plan.json,
flight.csv, flight.json)"""
import bisect
import csv
import fcntl
import json
import os
import pathlib
import queue
import shutil
import subprocess
import sys
import tempfile
import threading
import time

SKIP = 77
OUT = pathlib.Path(sys.argv[1]).resolve()
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what, flush=True)
    if not ok:
        failures.append(what)


# ---- what the page must show, from the pipeline's files -----------------------------------------

def expected_model():
    plan = json.loads((OUT / "plan.json").read_text())
    flight = json.loads((OUT / "flight.json").read_text())
    tracks = {}
    with open(OUT / "flight.csv", newline="") as f:
        # The first line is the log's provenance (docs/flight.md), not CSV.
        for row in csv.DictReader(line for line in f if not line.startswith("#")):
            tracks.setdefault(int(row["uav"]), []).append((float(row["t"]), float(row["x"]), float(row["y"])))
    for rows in tracks.values():
        rows.sort()
    # A step's line is in place once every UAV has arrived at that step's waypoint, and never before
    # the line of the step before it.
    steps = len(plan["uavs"][0]["planned_arrival"])
    in_place, latest = [], 0.0
    for k in range(steps):
        latest = max([latest] + [u["planned_arrival"][k] for u in plan["uavs"]])
        in_place.append(latest)
    return plan, flight, tracks, in_place


def position(rows, t):
    times = [r[0] for r in rows]
    k = bisect.bisect_right(times, t)
    if k == 0:
        return rows[0][1:]
    if k == len(rows):
        return rows[-1][1:]
    (t0, x0, y0), (t1, x1, y1) = rows[k - 1], rows[k]
    a = (t - t0) / (t1 - t0) if t1 > t0 else 0.0
    return (x0 + a * (x1 - x0), y0 + a * (y1 - y0))


def report_data():
    html = (OUT / "report.html").read_text()
    start = html.index('<script type="application/json" id="gs-report-data">')
    start = html.index(">", start) + 1
    return json.loads(html[start:html.index("</script>", start)])


# ---- Chromium over the DevTools pipe -------------------------------------------------------------

class Browser:
    def __init__(self, exe, profile, log):
        to_chrome_r, to_chrome_w = os.pipe()
        from_chrome_r, from_chrome_w = os.pipe()
        # Chromium reads commands on fd 3 and writes replies on fd 4; put the pipe ends above any fd
        # the dup2s below could overwrite before they are read.
        high = [fcntl.fcntl(fd, fcntl.F_DUPFD, 10) for fd in (to_chrome_r, from_chrome_w)]

        def fds():
            os.dup2(high[0], 3)
            os.dup2(high[1], 4)

        args = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--no-default-browser-check",
                "--disable-background-networking", "--disable-component-update", "--disable-sync",
                "--disable-dev-shm-usage", "--window-size=1400,1100", f"--user-data-dir={profile}",
                "--remote-debugging-pipe", "about:blank"]
        self.proc = subprocess.Popen(args, stdin=subprocess.DEVNULL, stdout=log, stderr=log, preexec_fn=fds,
                                     pass_fds=(3, 4))
        for fd in (to_chrome_r, from_chrome_w, *high):
            os.close(fd)
        self.out = to_chrome_w
        self.next_id = 0
        self.replies = {}
        self.events = []
        self.incoming = queue.Queue()
        threading.Thread(target=self._read, args=(from_chrome_r,), daemon=True).start()
        self.session = None

    def _read(self, fd):
        buffer = b""
        while True:
            chunk = os.read(fd, 1 << 16)
            if not chunk:
                self.incoming.put(None)
                return
            buffer += chunk
            *messages, buffer = buffer.split(b"\0")
            for m in messages:
                self.incoming.put(json.loads(m))

    def _pump(self, deadline):
        try:
            m = self.incoming.get(timeout=max(0.01, deadline - time.monotonic()))
        except queue.Empty:
            return
        if m is None:
            raise RuntimeError("Chromium closed the DevTools pipe")
        if "id" in m:
            self.replies[m["id"]] = m
        else:
            self.events.append(m)

    def send(self, method, params=None, session=True, timeout=20):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session and self.session:
            message["sessionId"] = self.session
        os.write(self.out, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while self.next_id not in self.replies:
            if time.monotonic() > deadline:
                raise RuntimeError(f"no reply to {method} within {timeout} s")
            self._pump(deadline)
        reply = self.replies.pop(self.next_id)
        if "error" in reply:
            raise RuntimeError(f"{method}: {reply['error']}")
        return reply["result"]

    def evaluate(self, expression):
        r = self.send("Runtime.evaluate", {"expression": expression, "returnByValue": True, "awaitPromise": True})
        if "exceptionDetails" in r:
            raise RuntimeError(f"{expression}: {r['exceptionDetails'].get('text')}")
        return r["result"].get("value")

    def wait_for(self, expression, timeout=15):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            value = self.evaluate(expression)
            if value:
                return value
            time.sleep(0.05)
        raise RuntimeError(f"timed out waiting for {expression}")

    def close(self):
        try:
            self.send("Browser.close", session=False, timeout=5)
        except (RuntimeError, OSError):
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()


def main():
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if not exe:
        print("report_browser_test: no chromium (scripts/setup --browser installs it)", flush=True)
        return 1 if os.environ.get("GS_REQUIRE_BROWSER") == "1" else SKIP
    plan, flight, tracks, in_place = expected_model()
    data = report_data()
    team = plan["team_size"]
    colours = {u["uav"]: u["colour"] for u in data["uavs"]}
    t_first = min(rows[0][0] for rows in tracks.values())
    t_last = max(rows[-1][0] for rows in tracks.values())

    started = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="gs-report-browser-") as profile, \
            open(pathlib.Path(profile) / "chromium.log", "w+") as log:
        browser = Browser(exe, pathlib.Path(profile) / "profile", log)
        try:
            run(browser, data, plan, flight, tracks, in_place, team, colours, t_first, t_last)
        except RuntimeError as e:
            check(False, f"driving the browser: {e}")
        finally:
            browser.close()
            if failures:
                log.seek(0)
                print("chromium's output:\n" + log.read()[-3000:], flush=True)
    print(f"report_browser_test: {len(failures)} failures in {time.monotonic() - started:.1f} s", flush=True)
    return 1 if failures else 0


def run(browser, data, plan, flight, tracks, in_place, team, colours, t_first, t_last):
    target = browser.send("Target.createTarget", {"url": "about:blank"}, session=False)["targetId"]
    browser.session = browser.send("Target.attachToTarget", {"targetId": target, "flatten": True},
                                   session=False)["sessionId"]
    for domain in ("Runtime", "Log", "Network", "Page"):
        browser.send(domain + ".enable")
    url = (OUT / "report.html").as_uri()
    browser.send("Page.navigate", {"url": url})
    browser.wait_for("window.gsReport !== undefined && (gsReport.ready || gsReport.errors.length > 0)")
    check(browser.evaluate("gsReport.ready") is True, "the report finished loading")
    frames = browser.evaluate("Number(document.getElementById('time').max) + 1")
    check(frames == len(data["frames"]) and frames >= 2, f"the slider has one position per frame ({frames})")
    box = browser.evaluate("(() => { const r = document.getElementById('time').getBoundingClientRect();"
                           " return [r.left, r.top, r.width, r.height]; })()")

    def mouse(kind, x, y):
        browser.send("Input.dispatchMouseEvent", {"type": kind, "x": x, "y": y, "button": "left", "clickCount": 1})

    def key(name, code):
        for kind in ("rawKeyDown", "keyUp"):
            browser.send("Input.dispatchKeyEvent", {"type": kind, "key": name, "code": name,
                                                    "windowsVirtualKeyCode": code})

    def drag_to(fraction):
        y = box[1] + box[3] / 2
        mouse("mousePressed", box[0] + 0.5 * box[2], y)
        mouse("mouseMoved", box[0] + fraction * box[2], y)
        mouse("mouseReleased", box[0] + fraction * box[2], y)

    moves = [("drag to 30 %", lambda: drag_to(0.3)), ("arrow right", lambda: key("ArrowRight", 39)),
             ("drag to 55 %", lambda: drag_to(0.55)), ("drag to 80 %", lambda: drag_to(0.8)),
             ("End", lambda: key("End", 35)), ("Home", lambda: key("Home", 36)), ("drag to 12 %", lambda: drag_to(0.12))]
    seen = set()
    for what, move in moves:
        before = browser.evaluate("Number(document.getElementById('time').value)")
        move()
        index = browser.evaluate("Number(document.getElementById('time').value)")
        if what == "arrow right":
            check(index == before + 1, f"{what}: the slider moved one frame ({before} -> {index})")
        drawn = browser.wait_for(f"gsReport.drawn && gsReport.drawn.frame === {index} && gsReport.drawn")
        seen.add(index)
        t = drawn["t"]
        expected_t = t_first + (t_last - t_first) * index / (frames - 1)
        check(abs(t - expected_t) < 1e-6, f"{what}: frame {index} at t = {t:.3f} s (flight log spacing: {expected_t:.3f} s)")
        step = bisect.bisect_right(in_place, t) - 1
        on_duty = sum(1 for u in plan["uavs"] if step >= 0 and u["pose"][step] >= 0)
        uavs = drawn["uavs"]
        check(len(uavs) == team and sorted(u["uav"] for u in uavs) == list(range(team)),
              f"{what}: {len(uavs)} UAVs drawn, the plan has {team}")
        check(drawn["step"] == step, f"{what}: step {drawn['step']} shown, the plan has step {step} in place")
        got_duty = sum(1 for u in uavs if u["on_duty"])
        check(got_duty == on_duty, f"{what}: {got_duty} UAVs drawn on the lines, the plan has {on_duty} at step {step}")
        worst = max(((u["x"] - position(tracks[u["uav"]], t)[0]) ** 2 +
                     (u["y"] - position(tracks[u["uav"]], t)[1]) ** 2) ** 0.5 for u in uavs)
        check(worst < 0.02, f"{what}: UAVs drawn within {worst:.4f} m of the flight log")
        check_pixels(browser, data, tracks, t, colours, what)
    check(len(seen) >= 5, f"{len(seen)} different frames shown")

    rows = browser.evaluate("[...document.querySelectorAll('#table tbody tr')].map(r => [...r.cells].map(c => c.textContent))")
    check(len(rows) == team, f"Table I has {len(rows)} rows, one per UAV of {team}")
    for row, u in zip(rows, flight["uavs"]):
        check(row[1] == f"{u['total_distance']:.1f}", f"Table I, UAV {u['uav']}: distance {row[1]} m (flight.json {u['total_distance']:.1f})")

    errors = [e for e in browser.events if e["method"] == "Runtime.exceptionThrown"]
    errors += [e for e in browser.events if e["method"] == "Runtime.consoleAPICalled" and e["params"]["type"] in ("error", "assert")]
    errors += [e for e in browser.events if e["method"] == "Log.entryAdded" and e["params"]["entry"]["level"] == "error"]
    errors += [e for e in browser.events if e["method"] == "Network.loadingFailed"]
    check(not errors, f"no script or console errors ({json.dumps(errors)[:600]})")
    page_errors = browser.evaluate("gsReport.errors")
    check(page_errors == [], f"window.onerror saw nothing ({page_errors})")
    requests = [e["params"]["request"]["url"] for e in browser.events if e["method"] == "Network.requestWillBeSent"]
    outside = [u for u in requests if not (u == (OUT / "report.html").as_uri() or u.startswith("data:"))]
    check(not outside, f"nothing loaded from outside the page ({outside[:3]})")


def check_pixels(browser, data, tracks, t, colours, what):
    """At each UAV's place by the flight log, mapped onto the canvas from the map's geotransform,
    a pixel of its colour: the marker is really painted there, not only listed."""
    cols, rows = data["map"]["cols"], data["map"]["rows"]
    x0, y0 = data["map"]["origin"]
    res = data["map"]["resolution"]
    width, height = browser.evaluate("[document.getElementById('map').width, document.getElementById('map').height]")
    places = {u: position(tr, t) for u, tr in tracks.items()}
    for u, (x, y) in places.items():
        # Markers of UAVs close together overlap; only the one drawn last would show.
        if any(v != u and ((x - a) ** 2 + (y - b) ** 2) ** 0.5 < 4 * res * cols / width * 3 for v, (a, b) in places.items()):
            continue
        px, py = int((x - x0) / res * width / cols), int((y0 - y) / res * height / rows)
        rgb = browser.evaluate(f"[...document.getElementById('map').getContext('2d').getImageData({px}, {py}, 1, 1).data].slice(0, 3)")
        want = [int(colours[u][k:k + 2], 16) for k in (1, 3, 5)]
        check(max(abs(a - b) for a, b in zip(rgb, want)) <= 24, f"{what}: UAV {u} painted at ({px}, {py}): {rgb} ~ {want}")


if __name__ == "__main__":
    sys.exit(main())
