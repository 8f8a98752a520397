#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The Canopy authors
"""Runs the benchmark suite of an existing build and prints one Markdown table.

  bench/run.py BUILD_DIR [--baseline FILE] [--no-callgrind] [--quick]
                         [--cases CASE ...] [--out DIR] [--cpu-time]

BUILD_DIR is a build configured with -DBTCPP_BUILD_BENCHMARKS=ON (the script
builds nothing). Three passes over the same cases:
  1. canopy_bench         Google Benchmark: median time per step (wall, or CPU
                          with --cpu-time) and nodes per step
  2. canopy_bench_allocs  allocations per step; heap retained by one created tree
  3. canopy_bench_instr   under callgrind (skipped by --no-callgrind): instructions
                          per step, counting only canopy_bench_measured_steps()
--baseline reads instruction counts in the format of the shared reference
(`case iters Ir Ir_per_iter Ir_per_node`, e.g. btcpp-4.10-callgrind.txt).
The table goes to stdout; progress and the raw-output folder go to stderr.
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

# Issue 6's instruction targets, for the cases it names (other sizes of a
# family have none: sequence/1 is the floor of a tree tick, not 40 per node):
# (per, limit), "node" checks instr/node, "tick" instr/tick.
TARGETS = {
    "sequence/1000": ("node", 40), "fallback/1000": ("node", 40),
    "reactive/1000": ("node", 40), "deep/100": ("node", 40), "parallel/1000": ("node", 60),
    "port_int/1": ("tick", 150), "port_subtree3/1": ("tick", 150),
    "port_string64/1": ("tick", 250), "port_double_literal/1": ("tick", 100),
    "script_assign/1": ("tick", 200), "script_condition/1": ("tick", 250),
    "skipif_false/1": ("tick", 150),
    "logger_observer/100": ("node", 120), "logger_file2/100": ("node", 150),
    "create/10000": ("node", 4000),
}

TOGGLE = "canopy_bench_measured_steps"


def log(*parts):
    print(*parts, file=sys.stderr, flush=True)


def find_binary(build_dir, name):
    for candidate in (os.path.join(build_dir, "bench", name), os.path.join(build_dir, name)):
        if os.access(candidate, os.X_OK):
            return candidate
    sys.exit(f"run.py: {name} not found in {build_dir} or {build_dir}/bench "
             "(configure with -DBTCPP_BUILD_BENCHMARKS=ON and build first)")


# Cases that failed in any pass: the table is still printed, then the script
# exits with 1.
FAILURES = []


def run(cmd, check=True, **kwargs):
    result = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            **kwargs)
    if check and result.returncode != 0:
        sys.exit(f"run.py: {' '.join(cmd)} failed ({result.returncode}):\n{result.stderr}")
    return result


def gbench(binary, cases, out_json, min_time, repetitions):
    cmd = [binary, f"--benchmark_min_time={min_time}",
           f"--benchmark_repetitions={repetitions}",
           "--benchmark_out_format=json", f"--benchmark_out={out_json}"]
    if repetitions > 1:
        cmd.append("--benchmark_report_aggregates_only=true")
    # A failing case makes the driver exit with 1 after the others ran: the
    # JSON still holds every case, the failed ones marked.
    result = run(cmd + cases, check=False)
    try:
        with open(out_json) as f:
            data = json.load(f)
    except (OSError, ValueError) as error:
        sys.exit(f"run.py: {os.path.basename(binary)} failed ({result.returncode}), "
                 f"no results ({error}):\n{result.stderr}")
    results = {}
    for entry in data["benchmarks"]:
        aggregate = entry.get("aggregate_name")
        if aggregate not in (None, "median"):
            continue
        if entry.get("error_occurred"):
            message = f"{os.path.basename(binary)} {entry['name']}: {entry.get('error_message')}"
            log("  " + message)
            if message not in FAILURES:
                FAILURES.append(message)
            continue
        results[entry.get("run_name", entry["name"])] = entry
    if result.returncode != 0 and not FAILURES:
        sys.exit(f"run.py: {' '.join(cmd)} failed ({result.returncode}):\n{result.stderr}")
    return results


def to_ns(entry, key):
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[entry.get("time_unit", "ns")]
    return entry[key] * scale


def callgrind_iterations(ns_per_step, is_create, budget_ns):
    if ns_per_step is None or ns_per_step <= 0:
        return 3 if is_create else 100
    low = 3 if is_create else 10
    return int(max(low, min(200000, budget_ns / ns_per_step)))


def callgrind(instr, case, iterations, out_dir):
    safe = re.sub(r"[^A-Za-z0-9_.-]", "_", case)
    out_file = os.path.join(out_dir, f"callgrind.{safe}.out")
    cmd = ["valgrind", "--tool=callgrind", "--collect-atstart=no",
           f"--toggle-collect={TOGGLE}", f"--callgrind-out-file={out_file}",
           instr, case, str(iterations)]
    result = run(cmd, check=False)
    if result.returncode != 0:
        FAILURES.append(f"callgrind {case}: exit {result.returncode}: "
                        f"{(result.stderr.strip().splitlines() or [''])[-1]}")
        log("  " + FAILURES[-1])
        return None
    with open(out_file) as f:
        for line in f:
            if line.startswith(("summary:", "totals:")):
                return float(line.split()[1])
    return None


def count_instructions(instr, cases, times, out_dir, quick):
    """Instructions per step of each case; rounds sized from the timing run."""
    budget_ns = 1e6 if quick else 2e7  # native time per case, ~50x that under callgrind
    instructions = {}
    for i, case in enumerate(cases, 1):
        entry = times.get(case)
        ns = to_ns(entry, "cpu_time") if entry else None
        iterations = callgrind_iterations(ns, case.startswith("create/"), budget_ns)
        log(f"callgrind [{i}/{len(cases)}] {case} x{iterations}")
        ir = callgrind(instr, case, iterations, out_dir)
        if ir is not None:
            instructions[case] = ir / iterations
    return instructions


def load_baseline(path):
    baseline = {}
    try:
        with open(path) as f:
            for line in f:
                parts = line.split()
                if len(parts) == 5 and parts[0] != "case":
                    baseline[parts[0]] = float(parts[4])
    except (OSError, ValueError) as error:
        sys.exit(f"run.py: cannot read the baseline {path}: {error}")
    return baseline


def fmt(value, digits=0):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "-"
    if digits == 0:
        return f"{value:,.0f}"
    return f"{value:,.{digits}f}"


def target_cell(case, instr_tick, instr_node):
    if case not in TARGETS:
        return ""
    per, limit = TARGETS[case]
    value = instr_node if per == "node" else instr_tick
    if value is None:
        return f"≤{limit}/{per}"
    return f"≤{limit}/{per} {'✓' if value <= limit else '✗'}"


def print_table(cases, times, heap, instructions, baseline, time_key):
    columns = ["case", "nodes/tick", "ns/tick", "ns/node", "instr/tick", "instr/node",
               "allocs/tick", "retained B"]
    if baseline is not None:
        columns += ["4.10 instr/node", "vs 4.10"]
    columns.append("target")
    print("| " + " | ".join(columns) + " |")
    print("|---|" + "---:|" * (len(columns) - 2) + "---|")
    for case in cases:
        entry = times.get(case)
        nodes = entry["nodes"] if entry else None
        ns = to_ns(entry, time_key) if entry else None
        ns_node = ns / nodes if ns is not None and nodes else None
        instr_tick = instructions.get(case)
        instr_node = instr_tick / nodes if instr_tick is not None and nodes else None
        counted = heap.get(case, {})
        cells = [case, fmt(nodes, 1 if nodes and nodes != int(nodes) else 0), fmt(ns, 1),
                 fmt(ns_node, 2), fmt(instr_tick), fmt(instr_node, 1),
                 fmt(counted.get("allocs_per_step"), 2), fmt(counted.get("retained_bytes"))]
        if baseline is not None:
            base = baseline.get(case)
            ratio = base / instr_node if base and instr_node else None
            cells += [fmt(base, 1), f"{ratio:.1f}×" if ratio else "-"]
        cells.append(target_cell(case, instr_tick, instr_node))
        print("| " + " | ".join(cells) + " |")


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("build_dir")
    parser.add_argument("--baseline", help="reference instruction counts (4.10 format)")
    parser.add_argument("--no-callgrind", action="store_true", help="skip instruction counts")
    parser.add_argument("--quick", action="store_true", help="smoke run: tiny times and counts")
    parser.add_argument("--cases", nargs="+", help="cases to run (default: all, see `list`)")
    parser.add_argument("--out", help="folder for raw outputs (default: a new temp folder)")
    parser.add_argument("--cpu-time", action="store_true", help="ns from CPU time, not wall")
    args = parser.parse_args()

    timing = find_binary(args.build_dir, "canopy_bench")
    allocs = find_binary(args.build_dir, "canopy_bench_allocs")
    instr = find_binary(args.build_dir, "canopy_bench_instr")
    use_callgrind = not args.no_callgrind
    if use_callgrind and shutil.which("valgrind") is None:
        log("run.py: valgrind not found; running without instruction counts")
        use_callgrind = False

    # Read first: a wrong path must not cost the whole run.
    baseline = load_baseline(args.baseline) if args.baseline else None
    cases = args.cases or run([instr, "list"]).stdout.split()
    out_dir = args.out or tempfile.mkdtemp(prefix="canopy_bench_")
    os.makedirs(out_dir, exist_ok=True)
    log(f"raw outputs in {out_dir}")

    log(f"timing {len(cases)} cases ...")
    times = gbench(timing, cases, os.path.join(out_dir, "time.json"),
                   0.005 if args.quick else 0.2, 1 if args.quick else 3)
    log("counting allocations ...")
    heap = gbench(allocs, cases, os.path.join(out_dir, "allocs.json"),
                  0.002 if args.quick else 0.05, 1)

    instructions = count_instructions(instr, cases, times, out_dir, args.quick) \
        if use_callgrind else {}

    print_table(cases, times, heap, instructions, baseline,
                "cpu_time" if args.cpu_time else "real_time")
    log("ns/tick: median " + ("CPU" if args.cpu_time else "wall") + " time of Google Benchmark"
        " runs; instr: callgrind, ticking thread only; tick = one step (one creation for"
        " create/N, one loop iteration for tickloop_*)")
    if FAILURES:
        log(f"run.py: {len(FAILURES)} failure(s):")
        for failure in FAILURES:
            log("  " + failure)
        sys.exit(1)


if __name__ == "__main__":
    main()
