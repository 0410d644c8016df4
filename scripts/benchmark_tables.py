#!/usr/bin/env python3
"""The tables of BENCHMARKS.md from the raw results (scripts/regenerate-benchmarks.sh runs it).

  benchmark_tables.py gbench FILE.json TITLE
      Google Benchmark JSON (planner_benchmarks --benchmark_format=json) -> one Markdown table per
      benchmark family (BM_Tracking, BM_Fill, ...): the arguments, the label, the CPU time per
      iteration and every counter, as measured (medians when repetitions were run).
  benchmark_tables.py headline PAPER.json MOVINGAI.json...
      The "Headline" tables of `bulldozer bench paper` and `bench movingai` (--json) merged into one:
      a row per map, a column per planner compared against.
  benchmark_tables.py stamp CODE_HASH SETTINGS
      The line every generated block starts with: the commit, the hash of the code the tables
      describe (scripts/check-benchmarks.sh compares it), the machine and the settings.
"""
import json
import os
import re
import subprocess
import sys
import time


def number(v):
    if isinstance(v, (int,)) or (isinstance(v, float) and v.is_integer() and abs(v) < 1e6):
        return f"{int(v):,}"
    if isinstance(v, float):
        a = abs(v)
        if a == 0:
            return "0"
        if a < 1e-3 or a >= 1e6:
            return f"{v:.2e}"
        if a < 1:
            return f"{v:.4f}".rstrip("0")
        return f"{v:.3g}" if a < 100 else f"{v:.1f}"
    return str(v)


def table(columns, rows):
    out = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    for r in rows:
        out.append("| " + " | ".join(r) + " |")
    return "\n".join(out)


def gbench(path, title):
    data = json.load(open(path))
    entries = data["benchmarks"]
    # With repetitions, keep the medians; else every entry (skipping errors, reported apart).
    if any(e.get("aggregate_name") for e in entries):
        entries = [e for e in entries if e.get("aggregate_name") == "median"]
    families = {}
    errors = []
    for e in entries:
        if e.get("error_occurred"):
            errors.append(f"{e['name']}: {e.get('error_message', 'error')}")
            continue
        name = e.get("run_name", e["name"])
        family, _, args = name.partition("/")
        # The run's own settings, not arguments.
        args = "/".join(a for a in args.split("/") if a and not re.match(r"(iterations|min_time|repeats):", a))
        families.setdefault(family, []).append((args, e))
    ctx = data.get("context", {})
    print(f"### {title}\n")
    print(f"Google Benchmark on {ctx.get('num_cpus', '?')} CPUs at {ctx.get('mhz_per_cpu', '?')} MHz, "
          f"{'medians of ' + str(data['benchmarks'][0].get('repetitions', 1)) + ' repetitions' if any(e.get('aggregate_name') for e in data['benchmarks']) else 'one repetition'}; "
          "CPU time per iteration.\n")
    for family, items in families.items():
        counters = []
        for _, e in items:
            for k in e:
                if k in ("name", "family_index", "per_family_instance_index", "run_name", "run_type",
                         "repetitions", "repetition_index", "threads", "iterations", "real_time",
                         "cpu_time", "time_unit", "label", "aggregate_name", "aggregate_unit",
                         "error_occurred", "error_message"):
                    continue
                if isinstance(e[k], (int, float)) and k not in counters:
                    counters.append(k)
        labelled = any(e.get("label") for _, e in items)
        columns = ["arguments"] + (["label"] if labelled else []) + [
            f"CPU ({items[0][1].get('time_unit', 'ns')})"] + counters
        rows = []
        for args, e in items:
            row = [args or "-"] + ([e.get("label", "")] if labelled else []) + [number(e["cpu_time"])]
            row += [number(e[c]) if c in e else "" for c in counters]
            rows.append(row)
        print(f"#### {family}\n")
        print(table(columns, rows))
        print()
    if errors:
        print("Errors: " + "; ".join(errors) + "\n")


# bench movingai names the planners by their registry ids, bench paper by their table names.
SAME_PLANNER = {"astar": "A* native", "prm": "PRM 200", "rrt-connect": "RRT-Connect"}


def headline(paths):
    columns = ["maps"]
    rows = {}
    order = []
    for path in paths:
        data = json.load(open(path))
        for t in data["tables"]:
            if not t["title"].startswith("Headline"):
                continue
            scope = t["title"]
            for r in t["rows"]:
                m = re.search(r" on (\S+?)(\.map)?:", scope)
                key = r.get("Map") or (m.group(1) if m else scope)
                versus = SAME_PLANNER.get(r.get("Versus", "?"), r.get("Versus", "?"))
                if versus not in columns:
                    columns.append(versus)
                if key not in rows:
                    rows[key] = {}
                    order.append(key)
                success = r.get("Success Bulldozer", "?")
                other = r.get("Success other", "?")
                length = r.get("Bulldozer / other length", r.get("Bulldozer / other length ratio", "?"))
                rows[key][versus] = (f"{r.get('Other / Bulldozer time', '?')}, {success} / {other}, "
                                     f"{number(length)}")
    print("| " + " | ".join(["maps"] + [f"vs {c}: time ratio (other / Bulldozer), success, length "
                                           "ratio (Bulldozer / other)" if i == 0 else f"vs {c}"
                                           for i, c in enumerate(columns[1:])]) + " |")
    print("|" + "---|" * len(columns))
    for key in order:
        print("| " + " | ".join([key] + [rows[key].get(c, "") for c in columns[1:]]) + " |")
    print("\n(A time ratio above 1 means Bulldozer is faster.)")


def machine():
    model = "?"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    load = open("/proc/loadavg").read().split()[:3] if os.path.exists("/proc/loadavg") else ["?"]
    return f"{model}, {os.cpu_count()} CPUs (nproc), load {' '.join(load)} at the start"


def stamp(code, settings):
    commit = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    when = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    print(f"<!-- generated: code={code} commit={commit} -->")
    print(f"_Generated by `scripts/regenerate-benchmarks.sh` at commit {commit} on {machine()}, "
          f"{when}; settings: {settings}._\n")


def main(argv):
    if len(argv) >= 3 and argv[1] == "gbench":
        gbench(argv[2], argv[3] if len(argv) > 3 else os.path.basename(argv[2]))
    elif len(argv) >= 3 and argv[1] == "headline":
        headline(argv[2:])
    elif len(argv) == 4 and argv[1] == "stamp":
        stamp(argv[2], argv[3])
    else:
        print(__doc__, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
