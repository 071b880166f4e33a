#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Markdown tables of bench_core's JSON output (benchmark/README.md, section Core).

    ./build/bin/bench_core --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
        --benchmark_out=core.json --benchmark_out_format=json
    python3 benchmark/core_table.py core.json

Uses the median of the repetitions (or the single run when there are none).
"""
import json
import re
import statistics
import sys


def load(path):
    with open(path) as f:
        d = json.load(f)
    runs = {}
    for b in d["benchmarks"]:
        agg = b.get("aggregate_name")
        if agg not in (None, "median"):
            continue
        if agg is None and b["run_name"] in runs:
            continue
        runs[b["run_name"]] = b
    return d["context"], runs


def header(first, levels):
    print(f"| {first} | " + " | ".join(f"level {l}" for l in levels) + " |")
    print("|---|" + "---:|" * len(levels))


def baseline_rows(rows, levels, ncols):
    """Median over the rows of each level of the two fresh-copy baselines, ms."""
    for key, name in (("memcpy_ms", "fresh copy, ms"), ("thp_ms", "fresh copy into huge pages, ms"),
                      ("touched_ms", "memcpy into touched memory, ms")):
        cells = []
        for l in levels:
            v = [b[key] for k, b in rows.items() if k[-1] == l and key in b]
            cells.append(f"{statistics.median(v):.3g}" if v else "–")
        print(f"| {name} |" + " |" * (ncols - 1) + " " + " | ".join(cells) + " |")


def cell3(b):
    """A value-returning cell: / fresh copy, [/ fresh copy into huge pages], {/ memcpy into touched memory}."""
    return f"{b['ratio']:.2f} [{b['ratio_thp']:.2f}] {{{b['ratio_touched']:.2f}}}"


def transforms(runs):
    pat = re.compile(r"BM_(analysis|synthesis)(_alloc)?/level:(\d+)/area:(\d)/tbb:(\d)")
    rows = {False: {}, True: {}}
    for name, b in runs.items():
        m = pat.match(name)
        if m:
            op, alloc, level, area, tbb = m.group(1), bool(m.group(2)), int(m.group(3)), int(m.group(4)), int(m.group(5))
            rows[alloc][(op, area, tbb, level)] = b
    for alloc in (False, True):
        levels = sorted({k[3] for k in rows[alloc]})
        if not levels:
            continue
        if alloc:
            print("Value-returning API (`analyze`, `synthesize`: allocates its result) / a fresh copy of the same "
                  "bytes; in brackets, / the same copy into a buffer advised to use huge pages; in braces, / a memcpy "
                  "into memory already touched:\n")
        else:
            print("`_into` API (caller's storage) / memcpy into a touched destination; memcpy ms in brackets:\n")
        print("| operation | weights | threads | " + " | ".join(f"level {l}" for l in levels) + " |")
        print("|---|---|---|" + "---:|" * len(levels))
        for op in ("analysis", "synthesis"):
            for area in (0, 1):
                for tbb in (0, 1):
                    cells = []
                    for l in levels:
                        b = rows[alloc].get((op, area, tbb, l))
                        if not b:
                            cells.append("–")
                        elif alloc:
                            cells.append(cell3(b))
                        else:
                            cells.append(f"{b['ratio']:.2f} ({b['memcpy_ms']:.3g})")
                    print(f"| {op} | {'spherical' if area else 'uniform'} | {'TBB' if tbb else '1'} | "
                          + " | ".join(cells) + " |")
        if alloc:
            baseline_rows(rows[alloc], levels, 3)
        print()


def grid(runs, pattern):
    """Rows of a (row arg, level) benchmark: {(row, level): run}, and the sorted levels."""
    pat = re.compile(pattern)
    rows = {}
    for name, b in runs.items():
        m = pat.match(name)
        if m:
            rows[(m.group("row"), int(m.group("level")))] = b
    return rows, sorted({k[1] for k in rows})


def section(runs, pattern, title, first, names, cell):
    """Prints the table of a (row arg, level) benchmark; returns its rows and levels."""
    rows, levels = grid(runs, pattern)
    if levels:
        print(title + "\n")
        header(first, levels)
        for key, label in names:
            print(f"| {label} | " + " | ".join(cell(rows[(key, l)]) if (key, l) in rows else "–" for l in levels)
                  + " |")
    return rows, levels


def models(runs):
    rows, levels = section(
        runs, r"BM_model/level:(?P<level>\d+)/weights:(?P<row>\d/tbb:\d)",
        "`make_multiresolution_model` (geometry) / a fresh copy of the same bytes; in brackets, / the copy "
        "into huge pages; in braces, / a memcpy into memory already touched:", "weights",
        [(f"{w}/tbb:{t}", f"{name}, {'TBB' if t else '1 thread'}")
         for w, name in (("0", "uniform"), ("1", "spherical, precomputed and passed in"),
                         ("2", "spherical, named (built in the call)"))
         for t in (0, 1)],
        cell3)
    if levels:
        print("| spherical, named, 1 thread: ms per call | "
              + " | ".join(f"{rows[('2/tbb:0', l)]['real_time']:.3g}" if ("2/tbb:0", l) in rows else "–"
                           for l in levels) + " |")
        baseline_rows(rows, levels, 1)
        print()


def weights_in_cache(runs):
    _, levels = section(
        runs, r"BM_weights_in_cache/level:(?P<level>\d+)/weights:(?P<row>\d)",
        "Bottom blocks of the fused analysis / memcpy (memcpy ms in brackets):", "weights",
        [("0", "0: none (uniform)"), ("1", "1: one block's, in L1"), ("2", "2: the real table"),
         ("3", "3: 16 blocks', in L2")],
        lambda b: f"{b['ratio']:.2f} ({b['memcpy_ms']:.3g})")
    if levels:
        print()


def areas(runs):
    section(runs, r"BM_area_precompute(?P<row>_mpfr)?/level:(?P<level>\d+)",
            "Area precompute, exact / double (double ms in brackets):", "method",
            [(None, "Exact_spherical_area"), ("_mpfr", "pure MPFR, 128 bits")],
            lambda b: f"{b['ratio']:.2f} ({b['double_ms']:.3g})")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: core_table.py BENCH_CORE.json")
    ctx, runs = load(sys.argv[1])
    print(f"{ctx.get('num_cpus')} CPUs at {ctx.get('mhz_per_cpu')} MHz, run {ctx.get('date')}\n")
    transforms(runs)
    models(runs)
    weights_in_cache(runs)
    areas(runs)


if __name__ == "__main__":
    main()
