#!/usr/bin/env python3
"""ForestSweep.PairedTableComparesModesOnTheWorldsBothReach: forest_sweep.py --summary-only on a fixture.

Mode b against mode a at density 1.0: both reach seed 1 (12 m against 10 m, ratio 1.2), only a reaches seed 2,
only b seed 3 (a's run there collided), and neither seed 4. The paired row must say exactly that."""
import json
import os
import subprocess
import sys
import tempfile


def run(script, rows):
    with tempfile.TemporaryDirectory() as out:
        with open(os.path.join(out, "runs.json"), "w") as f:
            json.dump(rows, f)
        return subprocess.run([sys.executable, script, "--summary-only", "--out", out, "--densities", "1.0",
                               "--mode", "a:", "--mode", "b:"], capture_output=True, text=True, check=True).stdout


def row(mode, seed, reached, length, collision_free=True):
    return {"density": 1.0, "seed": seed, "mode": mode, "reached": reached, "collision_free": collision_free,
            "path_length": length, "status": "reached" if reached else "unreachable", "replanning_cycle_ms": 10.0,
            "travel_time_s": length, "stopped_time_s": 0.0, "optimum": None}


def main():
    script = sys.argv[1]
    rows = [row("a", 1, True, 10.0), row("b", 1, True, 12.0),
            row("a", 2, True, 20.0), row("b", 2, False, 50.0),
            row("a", 3, True, 30.0, collision_free=False), row("b", 3, True, 31.0),
            row("a", 4, False, 40.0), row("b", 4, False, 41.0)]
    text = run(script, rows)
    expected = "| 1.0 | b | 1 | 1.200 | 1.200 | 1 | 0 | 1 [3] | 1 [2] |"
    if expected not in text:
        print(f"expected the paired row\n  {expected}\nin\n{text}")
        return 1
    if "| 1.0 | a | 4 | 2 | 1 | - | - | - | - |" not in text:
        print(f"expected a's completion row (4 worlds, 2 reached, 1 collision, no reference) in\n{text}")
        return 1
    if "| density | mode | worlds | reached |" not in text:
        print(f"expected the completion table over all worlds (no reference: not 'passable') in\n{text}")
        return 1
    print("paired table as expected")
    return 0


if __name__ == "__main__":
    sys.exit(main())
