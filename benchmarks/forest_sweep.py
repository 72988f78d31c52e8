#!/usr/bin/env python3
"""Navigate seeded forests with FRTree in several configurations and summarise them against the known-map optimum.

For every density and seed: frtree_generate writes the forest, frtree_scenario_info --reference decides whether a
path exists for the footprint grown by --clearance (default 1 cm per side) and gives the optimum length (cached in
OUT/references.json), and frtree_navigate drives it once per mode (every driven path checked against the true world).
The summary gives per density and mode: completion over the passable worlds, collisions, length over optimal
(mean, median, 90th percentile, max) and the median whole replanning cycle. With --optimistic, the mode
'optimistic' is the idealised navigator of frtree_scenario_info --optimistic on the same worlds (a disc, unknown
space free, replanning after every scan; cached in OUT/optimistic.json): its length over its own known-map optimum
is what not knowing the map costs (docs/benchmarks.md, "The price of an unknown world"). With two or more modes a
paired table follows: each mode against the first on the worlds both reach, which separates a mode's effect from
which worlds it happens to finish. With --every-world no reference is searched and every world is navigated
(fresh forests, no passability filter): completion is over all worlds and only the paired lengths are given.

  benchmarks/forest_sweep.py --build build --densities 0.4 0.7 1.0 --seeds 1-50 --out /tmp/sweep \\
      --mode global: --mode paper:goal_selection=paper --jobs 2
"""
import argparse
import concurrent.futures as cf
import json
import math
import os
import re
import statistics
import subprocess
import sys


def seeds(text):
    out = []
    for part in text.split(","):
        a, _, b = part.partition("-")
        out.extend(range(int(a), int(b or a) + 1))
    return out


def reference(build, scenario, clearance):
    cmd = [f"{build}/bin/frtree_scenario_info", "--scenario", scenario, "--reference", "--clearance", str(clearance)]
    text = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    m = re.search(r"reference: ([0-9.]+) m", text)
    return float(m.group(1)) if m else None


def optimistic(build, scenario, clearance):
    """The optimistic grid navigator's run: a row like a navigation's, its length over its own grid optimum."""
    cmd = [f"{build}/bin/frtree_scenario_info", "--scenario", scenario, "--optimistic", "--clearance", str(clearance)]
    text = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    m = re.search(r"driven ([0-9.]+) m over a known-map optimum of ([0-9.]+) m", text)
    if not m:
        return {"reached": False, "collision_free": True, "status": "no way" if "no way" in text else "not reached"}
    return {"reached": True, "collision_free": "nearer an obstacle" not in text, "status": "reached",
            "path_length": float(m.group(1)), "grid_optimum": float(m.group(2))}


SENSOR_KEYS = ("fov_deg", "beams")  # mode parameters that set the scenario's sensor, not the planner


def with_sensor(scenario, params):
    """The scenario itself, or for a mode with fov_deg=X or beams=N a copy of it whose sensor sees X degrees with N
    beams (same reference)."""
    text, suffix = open(scenario).read(), ""
    for key in SENSOR_KEYS:
        values = [p.partition("=")[2] for p in params if p.startswith(key + "=")]
        if values:
            text = re.sub(key + r": [0-9.]+", f"{key}: {values[-1]}", text)
            suffix += f"_{key.partition('_')[0]}{values[-1]}"
    if not suffix:
        return scenario
    variant = scenario.replace(".yaml", f"{suffix}.yaml")
    with open(variant, "w") as out:
        out.write(text)
    return variant


def navigate(build, scenario, params, out_json, time_limit, reference_length):
    scenario = with_sensor(scenario, params)
    params = [p for p in params if p.partition("=")[0] not in SENSOR_KEYS]
    cmd = [f"{build}/bin/frtree_navigate", "--scenario", scenario, "--json", out_json, "--time-limit", str(time_limit)]
    if reference_length is not None:
        cmd += ["--reference-length", str(reference_length)]
    for p in params:
        cmd += ["--param", p]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode not in (0, 1):
        return {"error": proc.stderr.strip() or f"exit {proc.returncode}"}
    with open(out_json) as f:
        run = json.load(f)
    run.pop("path", None)
    return run


def percentile(values, q):
    v = sorted(values)
    k = min(len(v) - 1, max(0, int(round(q * (len(v) - 1)))))
    return v[k]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build")
    ap.add_argument("--densities", nargs="+", type=float, default=[0.4, 0.7, 1.0])
    ap.add_argument("--seeds", default="1-50")
    ap.add_argument("--out", required=True)
    ap.add_argument("--mode", action="append", default=[],
                    help="NAME:PARAM=VALUE,PARAM=VALUE (repeatable; default one mode 'default' with no parameters); "
                         "fov_deg=X and beams=N set the sensor's field of view and beam count instead of "
                         "planner parameters")
    ap.add_argument("--clearance", type=float, default=0.01)
    ap.add_argument("--time-limit", type=float, default=120.0)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--length", type=float, default=15.0)
    ap.add_argument("--summary-only", action="store_true",
                    help="print the tables again from OUT/runs.json (the forests' robot: max speed 1 m/s)")
    ap.add_argument("--width", type=float, default=5.0)
    ap.add_argument("--every-world", action="store_true",
                    help="navigate every world, passable or not, without a reference (paired lengths only)")
    ap.add_argument("--optimistic", action="store_true",
                    help="also run the optimistic grid navigator on every passable world (mode 'optimistic')")
    args = ap.parse_args()
    modes = []
    for m in args.mode or ["default:"]:
        name, _, params = m.partition(":")
        modes.append((name, [p for p in params.split(",") if p]))
    if args.summary_only:
        rows = json.load(open(os.path.join(args.out, "runs.json")))
        print_tables(rows, args.densities, mode_names(modes, rows))
        return 0
    os.makedirs(args.out, exist_ok=True)
    ref_file = os.path.join(args.out, "references.json")
    refs = json.load(open(ref_file)) if os.path.exists(ref_file) else {}

    worlds = []
    for d in args.densities:
        for s in seeds(args.seeds):
            scenario = os.path.join(args.out, f"forest_{d}_{s}.yaml")
            if not os.path.exists(scenario):
                subprocess.run([f"{args.build}/bin/frtree_generate", "forest", "--density", str(d), "--seed", str(s),
                                "--length", str(args.length), "--width", str(args.width), "--output", scenario],
                               check=True, capture_output=True)
            worlds.append((d, s, scenario))

    with cf.ThreadPoolExecutor(args.jobs) as pool:
        todo = {pool.submit(reference, args.build, sc, args.clearance): (d, s, sc) for d, s, sc in worlds
                if sc not in refs and not args.every_world}
        for f in cf.as_completed(todo):
            refs[todo[f][2]] = f.result()
        json.dump(refs, open(ref_file, "w"), indent=1)
        jobs = {}
        for d, s, sc in worlds:
            if not args.every_world and refs[sc] is None:
                continue
            optimum = None if args.every_world else refs[sc]
            for name, params in modes:
                out_json = os.path.join(args.out, f"run_{name}_{d}_{s}.json")
                jobs[pool.submit(navigate, args.build, sc, params, out_json, args.time_limit, optimum)] = (d, s, name)
        opt_file = os.path.join(args.out, "optimistic.json")
        opt = json.load(open(opt_file)) if os.path.exists(opt_file) else {}
        if args.optimistic and not args.every_world:
            for d, s, sc in worlds:
                if refs[sc] is not None and sc not in opt:
                    jobs[pool.submit(optimistic, args.build, sc, args.clearance)] = (d, s, "optimistic")
                elif refs[sc] is not None:
                    jobs[pool.submit(dict, opt[sc])] = (d, s, "optimistic")
        results = {}
        for f in cf.as_completed(jobs):
            results[jobs[f]] = f.result()
        if args.optimistic:
            for (d, s, name), r in results.items():
                if name == "optimistic":
                    opt[os.path.join(args.out, f"forest_{d}_{s}.yaml")] = dict(r)
            json.dump(opt, open(opt_file, "w"), indent=1)

    rows = []
    for (d, s, name), r in sorted(results.items()):
        sc = os.path.join(args.out, f"forest_{d}_{s}.yaml")
        r.update(density=d, seed=s, mode=name, optimum=None if args.every_world else refs[sc])
        if "path_length" in r and r["optimum"] is not None:
            r["over_optimal"] = r["path_length"] / r.get("grid_optimum", refs[sc])
        rows.append(r)
    json.dump(rows, open(os.path.join(args.out, "runs.json"), "w"), indent=1)
    print_tables(rows, args.densities, mode_names(modes, rows))
    return 0


def mode_names(modes, rows):
    """The modes asked for, then any other the rows hold (the optimistic navigator's), each once."""
    return list(dict.fromkeys([name for name, _ in modes] + [r["mode"] for r in rows]))


def print_tables(rows, densities, names):
    """The completion and length table, the travel-time table and, with two or more modes, the paired one."""
    summarize(rows, densities, names)
    summarize_paired(rows, densities, names)


def reached(r):
    """Reached the goal without touching anything."""
    return bool(r.get("reached") and r.get("collision_free"))


def summarize_paired(rows, densities, mode_names):
    """Each mode against the first on the worlds both reach: the ratio of driven lengths, geometric mean and median,
    how many are over 10% longer or shorter, and the worlds only one of the two reaches."""
    if len(mode_names) < 2:
        return
    first = mode_names[0]
    print()
    print(f"| density | mode | both reached | length / {first}'s: geometric mean | median | > 1.1 | < 0.9 "
          f"| reached only by the mode | only by {first} |")
    print("|---|---|---|---|---|---|---|---|---|")
    for d in densities:
        base = {r["seed"]: r for r in rows if r["density"] == d and r["mode"] == first}
        for name in mode_names[1:]:
            mine = {r["seed"]: r for r in rows if r["density"] == d and r["mode"] == name}
            both = [s for s in mine if s in base and reached(mine[s]) and reached(base[s])]
            ratios = [mine[s]["path_length"] / base[s]["path_length"] for s in both]
            only_mine = sorted(s for s in mine if reached(mine[s]) and not (s in base and reached(base[s])))
            only_base = sorted(s for s in base if reached(base[s]) and not (s in mine and reached(mine[s])))
            stat = (f"{math.exp(statistics.mean(math.log(x) for x in ratios)):.3f} | {statistics.median(ratios):.3f} "
                    f"| {sum(x > 1.1 for x in ratios)} | {sum(x < 0.9 for x in ratios)}") if ratios else "- | - | - | -"
            print(f"| {d} | {name} | {len(both)} | {stat} | {len(only_mine)} {only_mine} "
                  f"| {len(only_base)} {only_base} |")


def barn_score(r, max_speed):
    """BARN: reached x OT / clip(T, 2 OT, 8 OT), OT = the optimum's length at the maximum speed."""
    if not reached(r) or "travel_time_s" not in r:
        return 0.0
    ot = r["optimum"] / max_speed
    return ot / min(max(r["travel_time_s"], 2 * ot), 8 * ot)


def summarize(rows, densities, mode_names, max_speed=1.0):
    worlds = "passable" if any(r.get("optimum") is not None for r in rows) else "worlds"  # --every-world: all
    print(f"| density | mode | {worlds} | reached | collisions | length / optimal mean | median | p90 | max "
          f"| cycle median (ms) | not reached (seed: status) |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for d in densities:
        for name in mode_names:
            rs = [r for r in rows if r["density"] == d and r["mode"] == name]
            ok = [r for r in rs if reached(r)]
            coll = sum(1 for r in rs if r.get("collision_free") is False)
            ratios = [r["over_optimal"] for r in ok if "over_optimal" in r]
            cycles = [r["replanning_cycle_ms"] for r in rs if "replanning_cycle_ms" in r]
            failed = ", ".join(f"{r['seed']}: {r.get('status', r.get('error'))}" for r in rs if r not in ok)
            stat = (f"{statistics.mean(ratios):.2f} | {statistics.median(ratios):.2f} | {percentile(ratios, 0.9):.2f}"
                    f" | {max(ratios):.2f}") if ratios else "- | - | - | -"
            cyc = f"{statistics.median(cycles):.1f}" if cycles else "-"
            print(f"| {d} | {name} | {len(rs)} | {len(ok)} | {coll} | {stat} | {cyc} | {failed} |")
    print()
    print("| density | mode | reached | travel time mean (s) | median | stopped mean (s) | stopped / travel "
          "| emergency stops | score mean (passable) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for d in densities:
        for name in mode_names:
            rs = [r for r in rows if r["density"] == d and r["mode"] == name]
            ok = [r for r in rs if reached(r) and "travel_time_s" in r]
            if not rs:
                continue
            travel = [r["travel_time_s"] for r in ok]
            stopped = [r["stopped_time_s"] for r in ok]
            frac = sum(stopped) / sum(travel) if travel else 0.0
            stops = sum(r.get("emergency_stops", 0) for r in rs)
            scored = [r for r in rs if r.get("optimum") is not None]
            score = f"{statistics.mean(barn_score(r, max_speed) for r in scored):.3f}" if scored else "-"
            t = f"{statistics.mean(travel):.1f} | {statistics.median(travel):.1f}" if travel else "- | -"
            sm = f"{statistics.mean(stopped):.2f}" if stopped else "-"
            print(f"| {d} | {name} | {len(ok)} | {t} | {sm} | {100 * frac:.2f}% | {stops} | {score} |")


if __name__ == "__main__":
    sys.exit(main())
