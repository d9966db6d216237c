#!/usr/bin/python3
"""Runs the command-line cases of tests/bad-inputs/cases.json: each names a tool, its arguments,
the exit code and the exact stderr line expected, and checks that no output file was left behind.

Usage: run_cases.py BIN_DIR CASES_JSON [NAME_FILTER]
Arguments may use {data} (the folder of cases.json), {maps} (the repository's maps/),
{tmp} (a fresh scratch folder per case) and {freiburg} (../shared/maps/freiburg)."""
import json
import os
import pathlib
import shutil
import subprocess
import sys
import tempfile


def substitute(text: str, subs: dict) -> str:
    for key, value in subs.items():
        text = text.replace("{" + key + "}", value)
    return text


def main() -> int:
    bin_dir = pathlib.Path(sys.argv[1]).resolve()
    cases_file = pathlib.Path(sys.argv[2]).resolve()
    only = sys.argv[3] if len(sys.argv) > 3 else None
    data = cases_file.parent
    repo = data.parent.parent
    cases = json.loads(cases_file.read_text())
    failures = 0
    ran = 0
    for case in cases:
        if only and only not in case["name"]:
            continue
        with tempfile.TemporaryDirectory(prefix="gs-case-") as tmp:
            subs = {"data": str(data), "maps": str(repo / "maps"), "tmp": tmp,
                    "freiburg": str(repo.parent / "shared" / "maps" / "freiburg")}
            for name, text in case.get("files", {}).items():
                pathlib.Path(tmp, name).write_text(substitute(text, subs) if case.get("format_files") else text)
            for name, spec in case.get("derived", {}).items():
                # {"from": path, "truncate": n} or {"from": path, "replace": [old, new]}
                src = pathlib.Path(substitute(spec["from"], subs)).read_bytes()
                if "truncate" in spec:
                    src = src[: spec["truncate"]]
                if "replace" in spec:
                    src = src.replace(spec["replace"][0].encode(), spec["replace"][1].encode())
                pathlib.Path(tmp, name).write_bytes(src)
            args = [substitute(a, subs) for a in case["args"]]
            proc = subprocess.run([str(bin_dir / case["tool"])] + args, cwd=tmp, capture_output=True,
                                  text=True, timeout=case.get("timeout", 120))
            ran += 1
            stderr = proc.stderr.strip().replace(tmp + "/", "").replace(tmp, ".")
            problems = []
            if proc.returncode != case["exit"]:
                problems.append(f"exit {proc.returncode}, expected {case['exit']}")
            expected = case.get("stderr")
            if expected is not None:
                expected = substitute(expected, subs)
                if case.get("stderr_prefix"):
                    ok = stderr.startswith(expected)
                else:
                    ok = stderr == expected
                if not ok:
                    problems.append(f"stderr {stderr!r}\n      expected {expected!r}")
            if case["exit"] != 0 and "\n" in stderr:
                problems.append("more than one stderr line")
            for name in case.get("absent", []):
                if pathlib.Path(tmp, name).exists():
                    problems.append(f"{name} was written")
            leftovers = [p.name for p in pathlib.Path(tmp).iterdir() if ".tmp." in p.name]
            if leftovers:
                problems.append(f"temporary files left: {leftovers}")
            if problems:
                failures += 1
                print(f"FAIL {case['name']}: " + "; ".join(problems))
            else:
                print(f"ok   {case['name']}")
    print(f"{ran - failures} passed, {failures} failed")
    return 1 if failures or ran == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
