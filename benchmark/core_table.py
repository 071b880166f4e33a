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


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: core_table.py BENCH_CORE.json")
    ctx, runs = load(sys.argv[1])
    print(f"{ctx.get('num_cpus')} CPUs at {ctx.get('mhz_per_cpu')} MHz, run {ctx.get('date')}\n")
    pat = re.compile(r"BM_(analysis|synthesis)(_alloc)?/level:(\d+)/area:(\d)/tbb:(\d)")
    rows = {}
    for name, b in runs.items():
        m = pat.match(name)
        if not m:
            continue
        op, alloc, level, area, tbb = m.group(1), bool(m.group(2)), int(m.group(3)), int(m.group(4)), int(m.group(5))
        rows[(alloc, op, area, tbb, level)] = b
    levels = sorted({k[4] for k in rows})
    for alloc in (False, True):
        title = "value-returning API (allocates its result)" if alloc else "`_into` API (caller's storage)"
        print(f"Transform time / memcpy time, {title}; memcpy ms in brackets:\n")
        print("| operation | weights | threads | " + " | ".join(f"level {l}" for l in levels) + " |")
        print("|---|---|---|" + "---:|" * len(levels))
        for op in ("analysis", "synthesis"):
            for area in (0, 1):
                for tbb in (0, 1):
                    cells = []
                    for l in levels:
                        b = rows.get((alloc, op, area, tbb, l))
                        cells.append(f"{b['ratio']:.2f} ({b['memcpy_ms']:.3g})" if b else "–")
                    print(f"| {op} | {'spherical' if area else 'uniform'} | {'TBB' if tbb else '1'} | "
                          + " | ".join(cells) + " |")
        print()
    print("Area precompute, exact / double (double ms in brackets):\n")
    ap = re.compile(r"BM_area_precompute(_mpfr)?/level:(\d+)")
    ar = {}
    for name, b in runs.items():
        m = ap.match(name)
        if m:
            ar[(bool(m.group(1)), int(m.group(2)))] = b
    lv = sorted({k[1] for k in ar})
    print("| method | " + " | ".join(f"level {l}" for l in lv) + " |")
    print("|---|" + "---:|" * len(lv))
    for mpfr in (False, True):
        cells = []
        for l in lv:
            b = ar.get((mpfr, l))
            cells.append(f"{b['ratio']:.2f} ({b['double_ms']:.3g})" if b else "–")
        print(f"| {'pure MPFR, 128 bits' if mpfr else 'Exact_spherical_area'} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
