#!/usr/bin/python3
"""Interrupting a tool or the pipeline never leaves a partial output.

Usage: interrupt_test.py SOURCE_DIR BIN_DIR WORK_DIR

1. gs-fly (slowed by --physics-rate so it runs for a second or two on maps/corridor) is stopped by
   SIGINT, SIGTERM and SIGKILL at several moments, with and without an old output in place. Each
   output must then be absent, the old file or the complete new one (byte-identical to an
   uninterrupted run). SIGINT and SIGTERM must leave no temporary file; SIGKILL may leave one
   (docs/formats.md, "Interrupted runs"), which the next run must remove.
2. `make -f Makefile.pipeline` on maps/corridor is stopped (its whole process group, as Ctrl-C or
   a batch system would) at several moments. Every file present afterwards must equal the one an
   uninterrupted run makes; a second make must finish, leave every output equal to that run's
   and no temporary behind, and a third must rebuild nothing."""
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import time

SOURCE, BIN, WORK = (pathlib.Path(a).resolve() for a in sys.argv[1:4])
MAP = SOURCE / "maps" / "corridor" / "map.json"
failures = []


def check(ok: bool, what: str) -> None:
    if not ok:
        failures.append(what)
        print("FAIL " + what, flush=True)


def files_under(folder: pathlib.Path) -> dict:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def temporaries(folder: pathlib.Path) -> list:
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*") if ".tmp." in p.name)


def make(out: pathlib.Path, *targets: str, **popen) -> subprocess.Popen:
    cmd = ["make", "-s", "-f", "Makefile.pipeline", "MAP=maps/corridor", f"OUT={out}", f"BIN={BIN}", "GS=--quiet"]
    return subprocess.Popen(cmd + [str(out / t) for t in targets], cwd=SOURCE, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL, **popen)


def stop_after(proc: subprocess.Popen, delay: float, sig: int, group: bool = False) -> int:
    time.sleep(delay)
    try:
        if group:
            os.killpg(proc.pid, sig)
        else:
            proc.send_signal(sig)
    except ProcessLookupError:
        pass
    return proc.wait(timeout=120)


def main() -> int:
    if WORK.exists():
        shutil.rmtree(WORK)
    WORK.mkdir(parents=True)

    # The reference: the pipeline up to verify.json, uninterrupted.
    reference_dir = WORK / "reference"
    started = time.monotonic()
    rc = make(reference_dir, "verify.json").wait(timeout=300)
    make_duration = time.monotonic() - started
    check(rc == 0, f"reference make exited {rc}")
    reference = files_under(reference_dir)

    # ---- 1. gs-fly stopped at several moments ---------------------------------------------------
    fly_dir = WORK / "fly"
    fly_dir.mkdir()
    outputs = ["flight.json", "flight.csv"]

    def fly() -> subprocess.Popen:
        return subprocess.Popen([str(BIN / "gs-fly"), str(reference_dir / "plan.json"), "--map", str(MAP),
                                 "-o", str(fly_dir / "flight.json"), "--log", str(fly_dir / "flight.csv"),
                                 "--physics-rate", "5000", "--quiet"], stderr=subprocess.DEVNULL)

    started = time.monotonic()
    check(fly().wait(timeout=300) == 0, "gs-fly (uninterrupted) failed")
    duration = time.monotonic() - started
    new = {name: (fly_dir / name).read_bytes() for name in outputs}
    print(f"gs-fly takes {duration:.2f} s", flush=True)
    moments = [0.02, 0.4 * duration, 0.8 * duration]
    for k, sig in enumerate((signal.SIGINT, signal.SIGTERM, signal.SIGKILL)):
        for j, delay in enumerate(moments):
            old = b"old\n" if (j + k) % 2 else None
            for name in outputs:
                (fly_dir / name).unlink(missing_ok=True)
                if old is not None:
                    (fly_dir / name).write_bytes(old)
            rc = stop_after(fly(), delay, sig)
            what = f"gs-fly, {signal.Signals(sig).name} after {delay:.2f} s, {'old output' if old else 'no output'}"
            print(f"{what}: exit {rc}", flush=True)
            for name in outputs:
                path = fly_dir / name
                have = path.read_bytes() if path.exists() else None
                check(have in (old, new[name]), f"{what}: {name} is neither the old nor the new file")
                if rc == 0:
                    check(have == new[name], f"{what}: finished, but {name} is not the new file")
            left = temporaries(fly_dir)
            if sig != signal.SIGKILL:
                check(not left, f"{what}: temporaries left: {left}")
    # Whatever SIGKILL left is removed by the next complete run; plant such leftovers, since the
    # kills above rarely land in the instant of writing.
    dead = subprocess.Popen(["true"])
    dead.wait()
    for name in (f".flight.tmp.{dead.pid}.json", f".flight.tmp.{dead.pid}.csv"):
        (fly_dir / name).write_bytes(b"partial")
    check(fly().wait(timeout=300) == 0, "gs-fly after the kills failed")
    check(not temporaries(fly_dir), f"gs-fly: temporaries left after a complete run: {temporaries(fly_dir)}")
    check(all((fly_dir / n).read_bytes() == new[n] for n in outputs), "gs-fly: outputs differ after a complete run")

    # ---- 2. the pipeline stopped and resumed ----------------------------------------------------
    print(f"the pipeline takes {make_duration:.2f} s", flush=True)
    for n, (sig, when) in enumerate([(signal.SIGINT, 0.1), (signal.SIGTERM, 0.25), (signal.SIGKILL, 0.4),
                                     (signal.SIGINT, 0.6)]):
        delay = when * make_duration
        out = WORK / f"make{n}"
        what = f"make, {signal.Signals(sig).name} after {delay:.1f} s"
        rc = stop_after(make(out, "verify.json", start_new_session=True), delay, sig, group=True)
        done = sorted(n for n in ("polygon.json", "simple.json", "sweep.json", "poses.json", "plan.json",
                                  "flight.json", "verify.json") if (out / n).exists())
        print(f"{what}: exit {rc}, done: {' '.join(done) or 'nothing'}", flush=True)
        if out.exists():
            for name, data in files_under(out).items():
                if ".tmp." in name or name.endswith(".new"):
                    continue  # a temporary of a killed writer, or of make's parameter rule
                check(reference.get(name) == data, f"{what}: {name} is not what an uninterrupted run makes")
            left = temporaries(out)
            if sig != signal.SIGKILL:
                check(not left, f"{what}: temporaries left: {left}")
        rc = make(out, "verify.json").wait(timeout=300)
        check(rc == 0, f"{what}: resuming make exited {rc}")
        after = files_under(out)
        check(after == reference, f"{what}: after resuming, the outputs differ from an uninterrupted run: " +
              str(sorted(k for k in set(after) | set(reference) if after.get(k) != reference.get(k))))
        mtimes = {p: p.stat().st_mtime_ns for p in out.rglob("*") if p.is_file()}
        check(make(out, "verify.json").wait(timeout=300) == 0, f"{what}: third make failed")
        rebuilt = sorted(str(p.relative_to(out)) for p, t in mtimes.items() if p.stat().st_mtime_ns != t)
        check(not rebuilt, f"{what}: a third make rebuilt {rebuilt}")

    print(f"interrupt_test: {len(failures)} failures", flush=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
