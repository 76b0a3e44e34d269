#!/usr/bin/env python3
"""Compares a tree of tool outputs with the reference tree (scripts/regression).

--mode exact:     text files byte for byte, JSON equal after dropping timing fields;
--mode tolerance: the same tokens, numbers within a relative 1e-9 (absolute 1e-10).
Paths of the checkout and of the data folder are replaced by placeholders first, so that a clone
in another folder compares equal. Exit status 0 when every file matches, 1 otherwise.
--normalize DIR rewrites the files of DIR with the placeholders (a new reference) instead.
"""
import argparse
import json
import math
import os
import re
import sys

# JSON keys whose values are wall times, rates or counts of work that depend on the machine.
TIMING_KEYS = re.compile(r"(^|_)(seconds|time_s|run_time_s|structure_time_s|interactions_per_s|time_share)$|^seconds_|^timing$")
# Counts of a solver's work and iterations (the tree code's pair and expansion evaluations, the
# circulation solve's iterations and restarts): at a loosened tolerance (--rel above 1e-9, the
# sanitizer build, whose other optimization level rounds differently) they are not compared, since
# a cell's accept-or-open decision and a Newton iteration's count switch on round-off near their
# thresholds; the quantities they produce are still compared. JSON keys, and CSV columns by name.
COUNT_KEYS = re.compile(r"(^|_)(evaluations|interactions|interactions_per_step|restarts|iterations|iterations_max)$")
# ABS: an undamped model's damping ratios are round-off (1e-15 to 1e-12, varying with the
# threads' summation order), so near zero numbers agree to an absolute 1e-10.
REL, ABS = 1e-9, 1e-10
NUMBER = re.compile(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")


STAGING = re.compile(r"[^\s'\"]*/\.staging-\d+/")


def normalize(text, subs):
    for old, new in subs:
        text = text.replace(old, new)
    # gnuplot scripts name the staging folder they were written in
    return STAGING.sub("<staging>/", text)


def strip_timing(node, counts=False):
    if isinstance(node, dict):
        return {k: strip_timing(v, counts) for k, v in node.items()
                if not TIMING_KEYS.search(k) and not (counts and COUNT_KEYS.search(k))}
    if isinstance(node, list):
        return [strip_timing(v, counts) for v in node]
    return node


def loose():
    return REL > 1e-9


def close(a, b):
    return a == b or abs(a - b) <= max(ABS, REL * max(abs(a), abs(b)))


def json_diff(a, b, path, exact):
    if isinstance(a, dict) and isinstance(b, dict):
        if set(a) != set(b):
            return f"{path}: keys differ: {sorted(set(a) ^ set(b))}"
        for k in a:
            d = json_diff(a[k], b[k], f"{path}.{k}", exact)
            if d:
                return d
        return None
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return f"{path}: {len(a)} vs {len(b)} entries"
        for i, (x, y) in enumerate(zip(a, b)):
            d = json_diff(x, y, f"{path}[{i}]", exact)
            if d:
                return d
        return None
    num = (int, float)
    if isinstance(a, num) and isinstance(b, num) and not isinstance(a, bool) and not isinstance(b, bool):
        if a == b or (not exact and close(float(a), float(b))):
            return None
        if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
            return None
        return f"{path}: {a!r} vs {b!r}"
    return None if a == b else f"{path}: {a!r} vs {b!r}"


def text_diff(a, b, exact, csv=False):
    if a == b:
        return None
    la, lb = a.splitlines(), b.splitlines()
    if len(la) != len(lb):
        return f"{len(la)} vs {len(lb)} lines"
    # a CSV file's count columns (COUNT_KEYS) are left out at a loosened tolerance
    skip = set()
    if csv and loose() and la:
        skip = {i for i, h in enumerate(la[0].split(",")) if COUNT_KEYS.search(h.strip())}
    for n, (x, y) in enumerate(zip(la, lb), 1):
        if x == y:
            continue
        if exact:
            return f"line {n}: {x[:120]!r} vs {y[:120]!r}"
        if skip and n > 1:
            fx, fy = x.split(","), y.split(",")
            if len(fx) == len(fy):
                x = ",".join(v for i, v in enumerate(fx) if i not in skip)
                y = ",".join(v for i, v in enumerate(fy) if i not in skip)
        tx, ty = NUMBER.split(x), NUMBER.split(y)
        nx, ny = NUMBER.findall(x), NUMBER.findall(y)
        if tx != ty or len(nx) != len(ny):
            return f"line {n}: {x[:120]!r} vs {y[:120]!r}"
        for u, v in zip(nx, ny):
            if not close(float(u), float(v)):
                return f"line {n}: {u} vs {v}"
    return None


def files(tree):
    out = set()
    for d, _, names in os.walk(tree):
        for f in names:
            out.add(os.path.relpath(os.path.join(d, f), tree))
    return out


def main():
    global REL
    ap = argparse.ArgumentParser()
    ap.add_argument("--mode", choices=["exact", "tolerance"], default="tolerance")
    ap.add_argument("--sub", action="append", default=[], help="OLD=NEW replaced before comparing")
    ap.add_argument("--normalize", metavar="DIR", help="rewrite DIR's files with placeholders")
    ap.add_argument("--rel", type=float, default=1e-9, help="relative tolerance (default 1e-9)")
    ap.add_argument("reference", nargs="?")
    ap.add_argument("output", nargs="?")
    a = ap.parse_args()
    REL = a.rel
    subs = [tuple(s.split("=", 1)) for s in a.sub]
    if a.normalize:
        for f in files(a.normalize):
            path = os.path.join(a.normalize, f)
            text = open(path, encoding="utf-8").read()
            new = normalize(text, subs)
            if new != text:
                open(path, "w", encoding="utf-8").write(new)
        return 0
    if not (a.reference and a.output):
        ap.error("a reference and an output tree (or --normalize DIR)")
    exact = a.mode == "exact"
    ref, out = files(a.reference), files(a.output)
    problems = []
    for f in sorted(ref - out):
        problems.append(f"{f}: missing from the new outputs")
    for f in sorted(out - ref):
        problems.append(f"{f}: not in the reference")
    for f in sorted(ref & out):
        x = normalize(open(os.path.join(a.reference, f), encoding="utf-8").read(), subs)
        y = normalize(open(os.path.join(a.output, f), encoding="utf-8").read(), subs)
        if f.endswith(".json"):
            c = not exact and loose()
            d = json_diff(strip_timing(json.loads(x), c), strip_timing(json.loads(y), c), f, exact)
        else:
            d = text_diff(x, y, exact, f.endswith(".csv"))
        if d:
            problems.append(f"{f}: {d}")
    compared = len(ref & out)
    for p in problems:
        print("regression: DIFF", p)
    print(f"regression: {compared} files compared ({a.mode}), {len(problems)} differ")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
