#!/usr/bin/python3
"""Runs the command-line cases of tests/bad-inputs/cases.json: each names a tool, its arguments,
the exit code and the exact stderr line expected, and checks that no output file was left behind.

Usage: run_cases.py BIN_DIR CASES_JSON [NAME_FILTER]

Arguments, file contents (with "format_files") and expected messages may use {data} (the folder
of cases.json), {maps} (the repository's maps/), {golden} (tests/golden/), {tmp} (a fresh scratch
folder per case, also the working directory) and {freiburg} (../shared/maps/freiburg).

A case may hold, besides "name", "tool", "args", "exit" and "stderr" (exact, or a prefix with
"stderr_prefix": true):
  "files":     {name: text}                  files written into {tmp}
  "derived":   {name: spec}                  files made from another file, spec:
                 "from": path                  the source (substituted)
                 "truncate": n                 keep the first n bytes
                 "replace": [old, new]         replace every occurrence of old (text)
                 "replace_first": [old, new]   replace the first occurrence only
                 "json_set": [[ptr, value]]    set JSON pointer ptr ("-" appends to an array)
                 "json_delete": [ptr]          remove the member or element at ptr
                 "append": text                append text (after any of the above)
               a source in {tmp} is read after the "before" runs, any other before them
  "generated": {name: spec}                  rasters made from scratch, spec:
                 {"png": {"width", "height"}}  a PNG whose header declares that size and whose
                                               data is missing (nothing to decode)
                 {"tiff": {"width", "height", "values", "bits", "pixel_size", "origin"}}
                                               an uncompressed float32 (or, with "bits": 8,
                                               8-bit) single-strip TIFF; "values" row by
                                               row (numbers, "nan", "inf", "-inf"; missing:
                                               the strip is declared but absent); "pixel_size"
                                               (with "origin") adds GeoTIFF georeferencing,
                                               "epsg" its CRS (projected, or geographic with
                                               "geographic": true), "nodata" GDAL's NoData
                                               tag (text), "palette" (8-bit only) a colour
                                               map: [[r, g, b], ...] 8-bit, rest black
  "before":    [{"tool", "args"}]            tools run in {tmp} before the case; each must exit 0
  "absent":    [name]                        files that must not exist afterwards
  "present":   [name]                        files that must exist afterwards
  "unchanged": [name]                        files whose bytes must be the same afterwards
  "timeout":   seconds (default 120)
Every failing case must print exactly one stderr line, and no temporary file (*.tmp.*) may be
left in {tmp}."""
import json
import os
import pathlib
import struct
import subprocess
import sys
import tempfile
import zlib


# The cases check the one error line. A stage that runs past a second before it fails would add
# progress lines to it (in a slow build, under the sanitizers), so progress is off here; what it
# shows is checked by progress_help_version_test.py.
TOOL_ENV = dict(os.environ, GS_PROGRESS="none")


def substitute(text: str, subs: dict) -> str:
    for key, value in subs.items():
        text = text.replace("{" + key + "}", value)
    return text


def pointer_tokens(pointer: str) -> list:
    if pointer == "":
        return []
    if not pointer.startswith("/"):
        raise ValueError(f"JSON pointer {pointer!r} must start with /")
    return [t.replace("~1", "/").replace("~0", "~") for t in pointer[1:].split("/")]


def json_parent(doc, pointer: str):
    tokens = pointer_tokens(pointer)
    if not tokens:
        raise ValueError("cannot edit the document root")
    node = doc
    for t in tokens[:-1]:
        node = node[int(t)] if isinstance(node, list) else node[t]
    return node, tokens[-1]


def json_set(doc, pointer: str, value) -> None:
    node, last = json_parent(doc, pointer)
    if isinstance(node, list):
        if last == "-":
            node.append(value)
        else:
            node[int(last)] = value
    else:
        node[last] = value


def json_delete(doc, pointer: str) -> None:
    node, last = json_parent(doc, pointer)
    if isinstance(node, list):
        del node[int(last)]
    else:
        del node[last]


def derive(spec: dict, subs: dict) -> bytes:
    data = pathlib.Path(substitute(spec["from"], subs)).read_bytes()
    if "truncate" in spec:
        data = data[: spec["truncate"]]
    if "replace" in spec:
        old, new = spec["replace"]
        if old.encode() not in data:
            raise ValueError(f"derived: {old!r} does not occur in {spec['from']}")
        data = data.replace(old.encode(), new.encode())
    if "replace_first" in spec:
        old, new = spec["replace_first"]
        if old.encode() not in data:
            raise ValueError(f"derived: {old!r} does not occur in {spec['from']}")
        data = data.replace(old.encode(), new.encode(), 1)
    if "json_set" in spec or "json_delete" in spec:
        doc = json.loads(data)
        for pointer, value in spec.get("json_set", []):
            json_set(doc, pointer, value)
        for pointer in spec.get("json_delete", []):
            json_delete(doc, pointer)
        data = (json.dumps(doc, indent=1) + "\n").encode()
    if "append" in spec:
        data += spec["append"].encode()
    return data


def png_chunk(kind: bytes, body: bytes) -> bytes:
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))


def generate_png(spec: dict) -> bytes:
    # 8-bit grey, header only: a decoder that trusted the size would allocate width x height.
    ihdr = struct.pack(">IIBBBBB", spec["width"], spec["height"], 8, 0, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) + png_chunk(b"IEND", b"")


def generate_tiff(spec: dict) -> bytes:
    width, height = spec["width"], spec["height"]
    values = spec.get("values")
    pixels = b""
    byte = spec.get("bits") == 8  # 8-bit unsigned samples instead of float32
    if values is not None:
        if len(values) != width * height:
            raise ValueError("tiff: values must have width x height entries")
        if byte:
            pixels = bytes(int(v) for v in values)
        else:
            floats = [float(v) for v in values]  # float("nan"), float("-inf") work too
            pixels = struct.pack("<" + "f" * len(floats), *floats)
    entries = []  # (tag, type, count, value bytes)
    short, long_, double = 3, 4, 12

    def add(tag, kind, vals):
        fmt = {short: "H", long_: "I", double: "d"}[kind]
        entries.append((tag, kind, len(vals), struct.pack("<" + fmt * len(vals), *vals)))

    strip_offset = 8  # pixels follow the header directly
    palette = spec.get("palette")
    if palette is not None and not byte:
        raise ValueError("tiff: a palette needs \"bits\": 8")
    add(256, long_, [width])
    add(257, long_, [height])
    add(258, short, [8 if byte else 32])  # bits per sample
    add(259, short, [1])            # no compression
    add(262, short, [3 if palette is not None else 1])  # palette, or black is zero
    if palette is not None:        # ColorMap: 256 reds, then greens, then blues, 16 bits each
        entries_rgb = [list(c) for c in palette] + [[0, 0, 0]] * (256 - len(palette))
        add(320, short, [c[k] * 257 for k in range(3) for c in entries_rgb])
    add(273, long_, [strip_offset])
    add(277, short, [1])            # samples per pixel
    add(278, long_, [height])       # rows per strip
    add(279, long_, [width * height * (1 if byte else 4)])
    add(339, short, [1 if byte else 3])  # sample format: unsigned integer or IEEE float
    if "pixel_size" in spec:
        size = spec["pixel_size"]
        ox, oy = spec.get("origin", [0.0, 0.0])
        add(33550, double, [size, size, 0.0])                # ModelPixelScale
        add(33922, double, [0.0, 0.0, 0.0, ox, oy, 0.0])     # ModelTiepoint
        keys = [(1025, 1)]                                   # GeoKeys: raster is area
        if "epsg" in spec:  # model type 2 geographic, 1 projected; then the CRS's own key
            geographic = spec.get("geographic", False)
            keys += [(1024, 2 if geographic else 1), (2048 if geographic else 3072, spec["epsg"])]
        keys.sort()
        add(34735, short, [1, 1, 0, len(keys)] + [v for k, value in keys for v in (k, 0, 1, value)])
    if "nodata" in spec:
        text = spec["nodata"].encode() + b"\0"
        entries.append((42113, 2, len(text), text))  # GDAL_NODATA, ASCII
    entries.sort()
    ifd_offset = 8 + len(pixels)
    ifd_offset += ifd_offset % 2
    out_values = b""  # entries too long for their 4-byte slot follow the table
    extra_offset = ifd_offset + 2 + 12 * len(entries) + 4
    table = b""
    for tag, kind, count, raw in entries:
        if len(raw) <= 4:
            table += struct.pack("<HHI", tag, kind, count) + raw.ljust(4, b"\0")
        else:
            table += struct.pack("<HHII", tag, kind, count, extra_offset + len(out_values))
            out_values += raw + b"\0" * (len(raw) % 2)  # values start on a word boundary
    head = b"II*\0" + struct.pack("<I", ifd_offset)
    body = pixels + b"\0" * (ifd_offset - 8 - len(pixels))
    return head + body + struct.pack("<H", len(entries)) + table + b"\0\0\0\0" + out_values


def generate(spec: dict) -> bytes:
    if "png" in spec:
        return generate_png(spec["png"])
    if "tiff" in spec:
        return generate_tiff(spec["tiff"])
    raise ValueError(f"generated: unknown kind in {spec}")


def run_case(case: dict, bin_dir: pathlib.Path, repo: pathlib.Path, data: pathlib.Path, tmp: str) -> list:
    subs = {"data": str(data), "maps": str(repo / "maps"), "golden": str(repo / "tests" / "golden"),
            "tmp": tmp, "freiburg": str(repo.parent / "shared" / "maps" / "freiburg")}
    for name, text in case.get("files", {}).items():
        pathlib.Path(tmp, name).write_text(substitute(text, subs) if case.get("format_files") else text)
    for name, spec in case.get("generated", {}).items():
        pathlib.Path(tmp, name).write_bytes(generate(spec))
    derived = case.get("derived", {})
    later = {n for n, spec in derived.items() if spec["from"].startswith("{tmp}")}
    for name in derived.keys() - later:
        pathlib.Path(tmp, name).write_bytes(derive(derived[name], subs))
    for step in case.get("before", []):
        proc = subprocess.run([str(bin_dir / step["tool"])] + [substitute(a, subs) for a in step["args"]],
                              cwd=tmp, capture_output=True, text=True, errors="replace",
                              timeout=case.get("timeout", 120), env=TOOL_ENV)
        if proc.returncode != 0:
            return [f"before: {step['tool']} exited {proc.returncode}: {proc.stderr.strip()}"]
    for name in sorted(later):
        pathlib.Path(tmp, name).write_bytes(derive(derived[name], subs))
    unchanged = {name: pathlib.Path(tmp, name).read_bytes() for name in case.get("unchanged", [])}
    args = [substitute(a, subs) for a in case["args"]]
    try:
        proc = subprocess.run([str(bin_dir / case["tool"])] + args, cwd=tmp, capture_output=True,
                              text=True, errors="replace", timeout=case.get("timeout", 120), env=TOOL_ENV)
    except subprocess.TimeoutExpired:
        return [f"did not finish within {case.get('timeout', 120)} s"]
    stderr = proc.stderr.strip().replace(tmp + "/", "").replace(tmp, ".")
    problems = []
    if proc.returncode != case["exit"]:
        problems.append(f"exit {proc.returncode}, expected {case['exit']}")
    expected = case.get("stderr")
    if expected is not None:
        expected = substitute(expected, subs)
        ok = stderr.startswith(expected) if case.get("stderr_prefix") else stderr == expected
        if not ok:
            problems.append(f"stderr {stderr!r}\n      expected {expected!r}")
    if case["exit"] != 0 and "\n" in stderr:
        problems.append("more than one stderr line")
    for name in case.get("absent", []):
        if pathlib.Path(tmp, name).exists():
            problems.append(f"{name} was written")
    for name in case.get("present", []):
        if not pathlib.Path(tmp, name).exists():
            problems.append(f"{name} was not written")
    for name, before in unchanged.items():
        path = pathlib.Path(tmp, name)
        if not path.exists() or path.read_bytes() != before:
            problems.append(f"{name} was changed")
    leftovers = sorted(str(p.relative_to(tmp)) for p in pathlib.Path(tmp).rglob("*") if ".tmp." in p.name)
    if leftovers:
        problems.append(f"temporary files left: {leftovers}")
    return problems


def main() -> int:
    bin_dir = pathlib.Path(sys.argv[1]).resolve()
    cases_file = pathlib.Path(sys.argv[2]).resolve()
    only = sys.argv[3] if len(sys.argv) > 3 else None
    data = cases_file.parent
    repo = data.parent.parent
    cases = json.loads(cases_file.read_text())
    names = [c["name"] for c in cases]
    duplicates = sorted({n for n in names if names.count(n) > 1})
    if duplicates:
        print(f"duplicate case names: {duplicates}")
        return 1
    failures = 0
    ran = 0
    for case in cases:
        if only and only not in case["name"]:
            continue
        with tempfile.TemporaryDirectory(prefix="gs-case-") as tmp:
            ran += 1
            try:
                problems = run_case(case, bin_dir, repo, data, tmp)
            except (OSError, ValueError, KeyError, IndexError, TypeError, struct.error) as e:
                problems = [f"bad case: {type(e).__name__}: {e}"]
            if problems:
                failures += 1
                print(f"FAIL {case['name']}: " + "; ".join(problems))
            else:
                print(f"ok   {case['name']}")
    print(f"{ran - failures} passed, {failures} failed")
    return 1 if failures or ran == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
