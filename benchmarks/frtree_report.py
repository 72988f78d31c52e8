#!/usr/bin/python3
"""Summary and plots of an frtree_benchmark database (built by ompl_benchmark_statistics).

Writes <stem>_summary.md and <stem>_summary.csv (the paper's Table II per group of worlds: complete rate, length
scale, collision free; plus length over the known-map reference, FRTree's module times, and the wall time spent in
scans and ground-truth checks, which is not planning time) and PNG plots in <out-dir>/plots.

Usage: /usr/bin/python3 frtree_report.py --db DB --out-dir DIR [--stem NAME] [--command TEXT]
"""

import argparse
import csv
import math
import os
import sqlite3
import statistics
import sys

PLANNER_ORDER = ["FRTree", "RRTstar", "RRTXstatic", "RecedingHorizonRRTstar", "RecedingHorizonRRTXstatic"]
MODULES = [("tree_construction_time", "tree construction"), ("goal_selection_time", "goal selection"),
           ("trajectory_optimization_time", "trajectory optimization"), ("replanning_cycle_time", "whole cycle")]
RUN_COLUMNS = ["reached_goal", "collision_free", "reached_safely", "length_scale", "length_over_optimal",
               "path_length", "optimal_length", "planning_time", "scan_time", "ground_truth_time", "time",
               "replans", "travel_time", "stopped_time", "score"] + [m[0] for m in MODULES]
# The paper's Table II (forest, five start-goal pairs per density): complete rate, length scale, collision free.
PAPER = {"0.4": {"FRTree": (1.0, 1.12, True), "RRTX": (0.7, 1.46, True), "FASTER": (0.8, 1.45, True)},
         "0.7": {"FRTree": (1.0, 1.65, True), "RRTX": (0.0, None, None), "FASTER": (1.0, 1.73, False)},
         "1.0": {"FRTree": (1.0, 1.10, True), "RRTX": (0.0, None, None), "FASTER": (1.0, 1.25, False)}}


def planner_key(name):
    return (PLANNER_ORDER.index(name) if name in PLANNER_ORDER else len(PLANNER_ORDER), name)


def group_key(group):
    parts = group.split()
    if parts and parts[0] == "forest" and len(parts) == 2:
        try:
            return (0, float(parts[1]), group)
        except ValueError:
            pass
    return (1, 0.0, group)


def load_runs(db):
    conn = sqlite3.connect(db)
    c = conn.cursor()
    have = {row[1] for row in c.execute("PRAGMA table_info(runs)")}
    exp_have = {row[1] for row in c.execute("PRAGMA table_info(experiments)")}
    cols = ", ".join(("r." + col if col in have else "NULL") + " AS " + col for col in RUN_COLUMNS)
    group = "e.category" if "category" in exp_have else "e.name"
    feasible = "e.feasible" if "feasible" in exp_have else "1"
    world = "e.world" if "world" in exp_have else "e.name"
    query = ("SELECT p.name, %s, %s, %s, %s FROM runs r JOIN experiments e ON e.id = r.experimentid "
             "JOIN plannerConfigs p ON p.id = r.plannerid" % (group, world, feasible, cols))
    runs = []
    for row in c.execute(query):
        run = dict(zip(["planner", "group", "world", "feasible"] + RUN_COLUMNS, row))
        run["planner"] = run["planner"].replace("geometric_", "")
        runs.append(run)
    info = c.execute("SELECT COUNT(*), MIN(timelimit), MAX(timelimit), MIN(runcount), MAX(runcount), "
                     "MIN(hostname), MIN(date) FROM experiments").fetchone()
    conn.close()
    return runs, info


def mean(values):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def percentile(values, q):
    """The q-quantile, nearest rank (None when empty)."""
    values = sorted(v for v in values if v is not None)
    if not values:
        return None
    return values[min(len(values) - 1, max(0, math.ceil(q * len(values)) - 1))]


def aggregate(runs):
    """Per (group, planner): rates over the feasible worlds' runs."""
    table = {}
    for r in runs:
        table.setdefault((r["group"], r["planner"]), []).append(r)
    rows = {}
    for (group, planner), rs in table.items():
        feasible = [r for r in rs if r["feasible"] in (1, None)]
        with_path = [r for r in feasible if r["collision_free"] is not None]
        reached = [r for r in feasible if r["reached_goal"] == 1]
        rows[(group, planner)] = {
            "group": group, "planner": planner,
            "worlds": len({r["world"] for r in rs}), "feasible_worlds": len({r["world"] for r in feasible}),
            "runs": len(feasible),
            "complete_rate": mean([r["reached_goal"] for r in feasible]),
            "collision_free_rate": mean([r["collision_free"] for r in with_path]),
            "collisions": sum(1 for r in with_path if r["collision_free"] == 0),
            "safe_complete_rate": mean([r["reached_safely"] or 0 for r in feasible]),
            "length_scale_mean": mean([r["length_scale"] for r in reached]),
            "length_over_optimal_mean": mean([r["length_over_optimal"] for r in reached]),
            "length_over_optimal_median": median([r["length_over_optimal"] for r in reached]),
            "length_over_optimal_p90": percentile([r["length_over_optimal"] for r in reached], 0.9),
            "length_over_optimal_max": max([r["length_over_optimal"] for r in reached
                                            if r["length_over_optimal"] is not None], default=None),
            "path_length_mean": mean([r["path_length"] for r in reached]),
            "optimal_length_mean": mean([r["optimal_length"] for r in reached]),
            "planning_time_median": median([r["planning_time"] for r in feasible]),
            "scan_time_median": median([r["scan_time"] for r in feasible]),
            "ground_truth_time_median": median([r["ground_truth_time"] for r in feasible]),
            "replans_median": median([r["replans"] for r in feasible]),
            "travel_time_median": median([r["travel_time"] for r in reached]),
            "stopped_time_median": median([r["stopped_time"] for r in reached]),
            "score_mean": mean([r["score"] for r in feasible]),
        }
        for col, _ in MODULES:
            rows[(group, planner)][col + "_ms_median"] = median([r[col] for r in feasible if r[col]])
    return rows


def fmt(v, digits=2):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "N/A"
    return ("%." + str(digits) + "f") % v


def collision_cell(row):
    if row["collision_free_rate"] is None:
        return "N/A"
    if row["collisions"] == 0:
        return "yes"
    return "no (%d collided)" % row["collisions"]


def write_csv(rows, path):
    fields = ["group", "planner", "worlds", "feasible_worlds", "runs", "complete_rate", "collision_free_rate",
              "collisions", "safe_complete_rate", "length_scale_mean", "length_over_optimal_mean", "length_over_optimal_median",
              "length_over_optimal_p90", "length_over_optimal_max", "path_length_mean", "optimal_length_mean", "planning_time_median", "scan_time_median", "ground_truth_time_median",
              "replans_median", "travel_time_median", "stopped_time_median", "score_mean"] + [
                  m[0] + "_ms_median" for m in MODULES]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        for key in sorted(rows, key=lambda k: (group_key(k[0]), planner_key(k[1]))):
            w.writerow({k: ("" if rows[key][k] is None else rows[key][k]) for k in fields})


def markdown(rows, runs, info, args):
    groups = sorted({k[0] for k in rows}, key=group_key)
    planners = sorted({k[1] for k in rows}, key=planner_key)
    out = ["# Benchmark summary: %s" % args.stem, ""]
    if args.command:
        out += ["Reproduce: `%s`" % args.command, ""]
    limits = fmt(info[1], 1) if info[1] == info[2] else "%s-%s" % (fmt(info[1], 1), fmt(info[2], 1))
    out += ["%d experiments (one per world), %d runs; time limit %s s per run; %s run(s) per planner and world; "
            "host %s; started %s." % (info[0], len(runs), limits, info[4], info[5], info[6]), "",
            "Rates count the runs on worlds with a feasible known-map reference path only. *Complete*: the returned "
            "path ends within the goal tolerance (the paper's definition, collisions or not). *Collision free*: "
            "every returned path passed the dense exact-footprint check against the true world. *Length scale*: "
            "path length / straight-line start-goal distance (the paper's; paths stop within the goal tolerance, so "
            "it can dip below 1). *Length / optimal*: path length / reference length. Both are means over completed "
            "runs. Planning time excludes the sensor scans. *Travel time*: the simulated time of the drive, waits "
            "for plans included (FRTree; medians over completed runs). *Score*: the BARN challenge's, reached safely "
            "x OT / clip(travel time, 2 OT, 8 OT), OT = optimal length / max speed, mean over all feasible runs. A sensor-based planner that returned no path is judged on the "
            "trajectory it drove.", ""]
    for g in groups:
        present = [p for p in planners if (g, p) in rows]
        first = rows[(g, present[0])]
        out += ["## %s (%d worlds, %d feasible)" % (g, first["worlds"], first["feasible_worlds"]), "",
                "| | " + " | ".join(present) + " |", "|---|" + "---|" * len(present)]
        lines = [("Complete rate", lambda r: fmt(r["complete_rate"])),
                 ("Length scale", lambda r: fmt(r["length_scale_mean"])),
                 ("Collision free", collision_cell),
                 ("Complete and collision free", lambda r: fmt(r["safe_complete_rate"])),
                 ("Length / optimal, mean", lambda r: fmt(r["length_over_optimal_mean"], 3)),
                 ("Length / optimal, median / p90 / max", lambda r: "%s / %s / %s" % (
                     fmt(r["length_over_optimal_median"]), fmt(r["length_over_optimal_p90"]),
                     fmt(r["length_over_optimal_max"]))),
                 ("Planning time, median (s)", lambda r: fmt(r["planning_time_median"])),
                 ("Travel time, median (s)", lambda r: fmt(r["travel_time_median"], 1)),
                 ("Stopped time, median (s)", lambda r: fmt(r["stopped_time_median"])),
                 ("Score (BARN), mean", lambda r: fmt(r["score_mean"], 3)),
                 ("Runs", lambda r: str(r["runs"]))]
        for label, cell in lines:
            out.append("| %s | " % label + " | ".join(cell(rows[(g, p)]) for p in present) + " |")
        out.append("")
    forest = [g for g in groups if g.startswith("forest ")]
    if forest:
        out += ["## The paper's Table II (forest, 5 start-goal pairs per density)", "",
                "| density | FRTree | RRTX | FASTER |", "|---|---|---|---|"]
        for d in ["0.4", "0.7", "1.0"]:
            cells = []
            for p in ["FRTree", "RRTX", "FASTER"]:
                rate, scale, safe = PAPER[d][p]
                cells.append("%s / %s / %s" % (fmt(rate), fmt(scale), "N/A" if safe is None else ("yes" if safe else "no")))
            out.append("| %s | " % d + " | ".join(cells) + " |")
        out += ["", "(complete rate / length scale / collision free)", ""]
    if any((g, "FRTree") in rows for g in groups):
        out += ["## FRTree module times (median over runs of each run's median cycle, ms)", "",
                "| group | " + " | ".join(m[1] for m in MODULES) + " | replans | scan time (s) |",
                "|---|" + "---|" * (len(MODULES) + 2)]
        for g in groups:
            if (g, "FRTree") in rows:
                r = rows[(g, "FRTree")]
                out.append("| %s | " % g + " | ".join(fmt(r[m[0] + "_ms_median"], 3) for m in MODULES) +
                           " | %s | %s |" % (fmt(r["replans_median"], 0), fmt(r["scan_time_median"], 3)))
        out.append("")
    out += ["## Wall time outside planning (medians, s)", "", "| group | planner | scans | ground-truth check |",
            "|---|---|---|---|"]
    for key in sorted(rows, key=lambda k: (group_key(k[0]), planner_key(k[1]))):
        r = rows[key]
        out.append("| %s | %s | %s | %s |" % (key[0], key[1], fmt(r["scan_time_median"], 3),
                                              fmt(r["ground_truth_time_median"], 3)))
    out.append("")
    left_out = sorted({(r["group"], r["world"]) for r in runs if r["feasible"] == 0})
    out += ["## Worlds left out of the rates (no feasible known-map reference path)", ""]
    out += ["- %s: %s" % w for w in left_out] if left_out else ["None."]
    out.append("")
    return "\n".join(out)


def plots(rows, runs, out_dir, stem):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("frtree_report: matplotlib not found, no plots (use /usr/bin/python3)", file=sys.stderr)
        return []
    os.makedirs(os.path.join(out_dir, "plots"), exist_ok=True)
    groups = sorted({k[0] for k in rows}, key=group_key)
    planners = sorted({k[1] for k in rows}, key=planner_key)
    written = []

    def bars(metric, ylabel, name):
        fig, ax = plt.subplots(figsize=(max(6, 1.6 * len(groups) + 2), 4))
        width = 0.8 / max(1, len(planners))
        for i, p in enumerate(planners):
            xs = [j + (i - (len(planners) - 1) / 2) * width for j in range(len(groups))]
            ys = [rows[(g, p)][metric] if (g, p) in rows and rows[(g, p)][metric] is not None else 0.0 for g in groups]
            ax.bar(xs, ys, width, label=p)
        ax.set_xticks(range(len(groups)))
        ax.set_xticklabels(groups)
        ax.set_ylabel(ylabel)
        ax.legend(fontsize="small", loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=3)
        ax.grid(axis="y", alpha=0.3)
        fig.tight_layout()
        path = os.path.join(out_dir, "plots", "%s_%s.png" % (stem, name))
        fig.savefig(path, dpi=120)
        plt.close(fig)
        written.append(path)

    bars("complete_rate", "complete rate (feasible worlds)", "complete_rate")
    bars("length_scale_mean", "length scale (mean over completed runs)", "length_scale")
    bars("length_over_optimal_mean", "path length / reference length", "length_over_optimal")
    frtree = [r for r in runs if r["planner"] == "FRTree"]
    if frtree:
        fig, ax = plt.subplots(figsize=(7, 4))
        data = [[r[m[0]] for r in frtree if r[m[0]]] for m in MODULES]
        ax.boxplot([d if d else [float("nan")] for d in data], labels=[m[1] for m in MODULES])
        ax.set_yscale("log")
        ax.set_ylabel("ms per replanning cycle (each run's median)")
        ax.set_title("FRTree module times, %d runs" % len(frtree))
        ax.grid(axis="y", alpha=0.3)
        fig.tight_layout()
        path = os.path.join(out_dir, "plots", "%s_frtree_modules.png" % stem)
        fig.savefig(path, dpi=120)
        plt.close(fig)
        written.append(path)
    return written


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--db", required=True)
    parser.add_argument("--out-dir", required=True)
    parser.add_argument("--stem", default=None)
    parser.add_argument("--command", default="", help="the command that reproduces the run (for the summary)")
    args = parser.parse_args()
    args.stem = args.stem or os.path.splitext(os.path.basename(args.db))[0]
    runs, info = load_runs(args.db)
    if not runs:
        print("frtree_report: no runs in " + args.db, file=sys.stderr)
        return 1
    rows = aggregate(runs)
    os.makedirs(args.out_dir, exist_ok=True)
    write_csv(rows, os.path.join(args.out_dir, args.stem + "_summary.csv"))
    with open(os.path.join(args.out_dir, args.stem + "_summary.md"), "w") as f:
        f.write(markdown(rows, runs, info, args))
    for path in plots(rows, runs, args.out_dir, args.stem):
        print("frtree_report: wrote " + path)
    print("frtree_report: wrote %s_summary.md and %s_summary.csv in %s" % (args.stem, args.stem, args.out_dir))
    return 0


if __name__ == "__main__":
    sys.exit(main())
