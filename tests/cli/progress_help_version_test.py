#!/usr/bin/python3
"""What a user sees besides the outputs (issue 18, item 4): --version names the commit and the
libraries, --help gives every numeric option's default and every mission flag's unit and source,
and long stages show progress on stderr — a bar on a terminal, plain lines in a log, nothing with
--quiet — without changing a byte of their outputs.

Usage: progress_help_version_test.py BIN_DIR SOURCE_DIR SCRATCH_DIR

The progress runs use tests/golden/corridor (sweep, plan) as inputs. Runs on a terminal go
through a pseudo-terminal (python's pty module): stderr is then a tty to the tool."""
import os
import pathlib
import pty
import re
import select
import shutil
import subprocess
import sys
import time

TOOLS = ["gs-polygonize", "gs-simplify", "gs-sweep", "gs-cover", "gs-assign", "gs-certify", "gs-fly",
         "gs-verify", "gs-render", "gs-export", "gs-params"]
MISSION_FLAGS = ["--flight-height", "--sensor-range", "--target-height", "--alpha", "--epsilon",
                 "--min-hole-area", "--line-step", "--cover-margin", "--cover-band", "--max-speed",
                 "--max-acceleration", "--clearance"]
UNITS = ["m", "m^2", "m/s", "m/s^2"]  # every mission length in metres (gs-mission/2)

problems = []


def check(ok: bool, what: str) -> None:
    if not ok:
        problems.append(what)


def environment(progress: str | None) -> dict:
    env = dict(os.environ)
    env.pop("GS_PROGRESS", None)
    if progress is not None:
        env["GS_PROGRESS"] = progress
    return env


def run_on_terminal(cmd: list, cwd: pathlib.Path, progress: str | None = None) -> tuple[int, str]:
    """Runs cmd with stderr on a pseudo-terminal; returns the exit code and what reached it."""
    master, slave = pty.openpty()
    proc = subprocess.Popen(cmd, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=slave,
                            env=environment(progress))
    os.close(slave)
    seen = b""
    while True:
        ready, _, _ = select.select([master], [], [], 1.0)
        if ready:
            try:
                chunk = os.read(master, 65536)
            except OSError:  # EIO: the tool has closed its end
                break
            if not chunk:
                break
            seen += chunk
        elif proc.poll() is not None:
            break
    os.close(master)
    return proc.wait(timeout=600), seen.decode("utf-8", "replace")


def run_piped(cmd: list, cwd: pathlib.Path, progress: str | None = None) -> subprocess.CompletedProcess:
    # Bytes, decoded here: text mode would turn a bar's "\r" into "\n".
    proc = subprocess.run(cmd, cwd=cwd, stdin=subprocess.DEVNULL, capture_output=True, timeout=600,
                          env=environment(progress))
    return subprocess.CompletedProcess(proc.args, proc.returncode, proc.stdout.decode("utf-8", "replace"),
                                       proc.stderr.decode("utf-8", "replace"))


def check_version(bin_dir: pathlib.Path) -> None:
    lines = {
        "commit": r"commit  ([0-9a-f]{7,40}(-dirty)?|unknown)",
        "CGAL": r"CGAL    \d+\.\d+(\.\d+)?\S*",
        "GDAL": r"GDAL    \d+\.\d+\.\d+\S*( \(built against \d+\.\d+\.\d+\S*\))?",
        "OpenCV": r"OpenCV  \d+\.\d+\.\d+\S*( \(built against \d+\.\d+\.\d+\S*\))?",
        "Eigen": r"Eigen   \d+\.\d+\.\d+",
    }
    for tool in TOOLS:
        proc = run_piped([str(bin_dir / tool), "--version"], bin_dir)
        out = proc.stdout.splitlines()
        check(proc.returncode == 0, f"{tool} --version exited {proc.returncode}")
        check(bool(out) and re.fullmatch(re.escape(tool) + r" \d+\.\d+\.\d+", out[0]) is not None,
              f"{tool} --version: first line {out[:1]!r}, expected '{tool} <version>'")
        for name, pattern in lines.items():
            check(any(re.fullmatch(pattern, line) for line in out),
                  f"{tool} --version: no {name} line matching {pattern!r} in {out!r}")


def option_lines(help_text: str) -> list:
    """The option lines of CLI11's help: '  --name TYPE=DEFAULT   description'."""
    return [line.strip() for line in help_text.splitlines() if re.match(r"\s+-", line)]


def check_help(bin_dir: pathlib.Path) -> None:
    for tool in TOOLS:
        proc = run_piped([str(bin_dir / tool), "--help"], bin_dir)
        check(proc.returncode == 0, f"{tool} --help exited {proc.returncode}")
        lines = option_lines(proc.stdout)
        check(bool(lines), f"{tool} --help lists no options")
        for line in lines:
            names, _, rest = line.partition(" ")
            flag = names.split(",")[-1]
            # A numeric option needs its default (CLI11's "TYPE=value", or the description says).
            # CLI11 pads between the type and the description with two spaces or more.
            kind = re.split(r"\s{2,}", rest.strip(), maxsplit=1)[0]
            if re.match(r"(FLOAT|INT|UINT)", kind) and "REQUIRED" not in kind:
                check("=" in kind or "default:" in rest, f"{tool} --help: {flag} shows no default: {line!r}")
            if flag in MISSION_FLAGS:
                unit = re.search(r"\[([^\]]+)\]", rest)
                check(unit is not None and unit.group(1) in UNITS, f"{tool} --help: {flag} has no unit: {line!r}")
                check(re.search(r"default: --mission, else (the map's mission file, else )?-?[0-9.]+ \S+", rest)
                      is not None, f"{tool} --help: {flag} does not say where its default comes from: {line!r}")
        flags = [line.split(" ")[0].split(",")[-1] for line in lines]
        if tool in ("gs-cover", "gs-verify", "gs-certify"):
            threads = [line for line in lines if line.startswith("--threads")]
            check(bool(threads) and "=0" in threads[0], f"{tool} --help: --threads shows no default: {threads!r}")
        if tool not in ("gs-params",):
            check("--sensor-range" in flags or tool in ("gs-polygonize", "gs-simplify", "gs-fly"),
                  f"{tool} --help: no --sensor-range")


BAR = re.compile(r"\r(gs-[a-z]+: [^\r\n\[]+) \[[# ]+\] (\d+)%")
LINE = re.compile(r"(gs-[a-z]+: [^:\n]+): (\d+)0% \((ETA )?\d+( min \d+ s| h \d+ min| s)\)")


def check_progress(bin_dir: pathlib.Path, source: pathlib.Path, scratch: pathlib.Path) -> None:
    golden = source / "tests" / "golden" / "corridor"
    corridor = source / "maps" / "corridor" / "map.json"
    stages = {
        # tool: (arguments, outputs); gs-cover runs on two threads to report from several at once.
        "gs-cover": (lambda out: [str(golden / "sweep.json"), "--map", str(corridor), "--threads", "2",
                                  "-o", str(out / "poses.json")], ["poses.json"]),
        "gs-fly": (lambda out: [str(golden / "plan.json"), "--map", str(corridor), "-o", str(out / "flight.json"),
                                "--log", str(out / "flight.csv")], ["flight.json", "flight.csv"]),
        "gs-verify": (lambda out: [str(golden / "plan.json"), "--map", str(corridor), "--threads", "2",
                                   "-o", str(out / "verify.json")], ["verify.json"]),
    }
    for tool, (args, outputs) in stages.items():
        runs = {}
        for how in ("terminal", "terminal-quiet", "lines", "quiet"):
            out = scratch / tool / how
            shutil.rmtree(out, ignore_errors=True)
            out.mkdir(parents=True)
            cmd = [str(bin_dir / tool)] + args(out) + (["--quiet"] if "quiet" in how else [])
            if how == "lines":
                cmd += ["--progress", "lines"]
            if how.startswith("terminal"):
                code, text = run_on_terminal(cmd, out)
            else:
                started = time.monotonic()
                proc = run_piped(cmd, out)
                code, text, took = proc.returncode, proc.stderr, time.monotonic() - started
            check(code == 0, f"{tool} ({how}) exited {code}: {text.strip()[-300:]!r}")
            runs[how] = out
            bars = BAR.findall(text)
            if how == "terminal":
                check(bool(bars), f"{tool} on a terminal drew no progress bar: {text[-300:]!r}")
                check(all(label.startswith(tool + ": ") for label, _ in bars), f"{tool}: bar labels {bars[:3]!r}")
                check("\r\033[K" in text, f"{tool} on a terminal did not clear its bar when done")
            elif how == "lines":
                check("\r" not in text, f"{tool} with GS_PROGRESS=lines redrew a line: {text[-300:]!r}")
                progress = [l for l in text.splitlines() if "%" in l]
                check(all(LINE.fullmatch(l) for l in progress), f"{tool}: progress lines {progress!r}")
                # Lines appear only once a stage has run for a second: none from a quick run.
                check(not progress or took >= 1.0, f"{tool} took {took:.2f} s but printed {progress!r}")
            else:
                check("%" not in text, f"{tool} --quiet ({how}) showed progress: {text[-300:]!r}")
                check(text.strip() == "", f"{tool} --quiet ({how}) wrote to stderr: {text[-300:]!r}")
        for name in outputs:
            reference = (runs["quiet"] / name).read_bytes()
            for how in ("terminal", "terminal-quiet", "lines"):
                check((runs[how] / name).read_bytes() == reference,
                      f"{tool}: {name} differs between --quiet and {how}")


def check_slow_stage_lines(bin_dir: pathlib.Path, source: pathlib.Path, scratch: pathlib.Path) -> None:
    """A stage that runs for seconds prints plain lines in tens of percent, in order, ending at 100 %,
    and nothing else but its log line."""
    golden = source / "tests" / "golden" / "corridor"
    out = scratch / "slow"
    shutil.rmtree(out, ignore_errors=True)
    out.mkdir(parents=True)
    # A physics rate far above the default makes the corridor's flight take seconds.
    cmd = [str(bin_dir / "gs-fly"), str(golden / "plan.json"), "--map", str(source / "maps/corridor/map.json"),
           "--physics-rate", "20000", "-o", str(out / "flight.json"), "--log", str(out / "flight.csv")]
    started = time.monotonic()
    proc = run_piped(cmd, out)  # GS_PROGRESS unset: stderr is a pipe, so plain lines
    took = time.monotonic() - started
    check(proc.returncode == 0, f"slow gs-fly exited {proc.returncode}: {proc.stderr[-300:]!r}")
    lines = proc.stderr.splitlines()
    progress = [l for l in lines if LINE.fullmatch(l)]
    others = [l for l in lines if not LINE.fullmatch(l)]
    check(len(others) == 1 and others[0].startswith("gs-fly: ") and "mission time" in others[0],
          f"slow gs-fly: stderr besides progress: {others!r}")
    if took > 3:
        percents = [int(LINE.fullmatch(l).group(2)) * 10 for l in progress]
        check(bool(percents) and percents == sorted(set(percents)) and percents[-1] == 100,
              f"slow gs-fly ({took:.1f} s): progress lines {progress!r}")
        check(not percents or len(percents) <= 11, f"slow gs-fly: {len(percents)} progress lines")
    print(f"slow gs-fly took {took:.1f} s: {len(progress)} progress lines")


def check_environment(bin_dir: pathlib.Path, source: pathlib.Path, scratch: pathlib.Path) -> None:
    """GS_PROGRESS chooses when --progress does not, also against --quiet; --progress wins over it."""
    golden = source / "tests" / "golden" / "corridor"
    out = scratch / "environment"
    out.mkdir(parents=True, exist_ok=True)
    cmd = [str(bin_dir / "gs-cover"), str(golden / "sweep.json"), "--map", str(source / "maps/corridor/map.json"),
           "-o", str(out / "poses.json"), "--quiet"]
    forced = run_piped(cmd, out, "bar")
    check(forced.returncode == 0 and BAR.search(forced.stderr) is not None,
          f"GS_PROGRESS=bar --quiet on a pipe drew no bar: {forced.stderr[-300:]!r}")
    overruled = run_piped(cmd + ["--progress", "none"], out, "bar")
    check(overruled.returncode == 0 and overruled.stderr == "",
          f"--progress none under GS_PROGRESS=bar: {overruled.stderr[-300:]!r}")


def check_environment_errors(bin_dir: pathlib.Path) -> None:
    proc = run_piped([str(bin_dir / "gs-params"), "sweep"], bin_dir, "sometimes")
    check(proc.returncode == 2, f"GS_PROGRESS=sometimes: exit {proc.returncode}, expected 2")
    check(proc.stderr == 'gs-params: error: GS_PROGRESS: must be auto, bar, lines or none, got "sometimes" '
                         "(see gs-params --help)\n", f"GS_PROGRESS=sometimes: stderr {proc.stderr!r}")


def main() -> None:
    bin_dir, source, scratch = (pathlib.Path(a).resolve() for a in sys.argv[1:4])
    scratch.mkdir(parents=True, exist_ok=True)
    check_version(bin_dir)
    check_help(bin_dir)
    check_progress(bin_dir, source, scratch)
    check_slow_stage_lines(bin_dir, source, scratch)
    check_environment(bin_dir, source, scratch)
    check_environment_errors(bin_dir)
    for p in problems:
        print("FAIL:", p)
    if problems:
        sys.exit(1)
    print("progress, --help and --version: all checks passed")


if __name__ == "__main__":
    main()
