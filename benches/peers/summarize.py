"""Medians of the runs of benches/peers/run.sh: one table, and the JSON of --json.

usage: summarize.py OUT_DIR TIME_LIMIT [JSON]
"""

import json
import statistics
import sys

PROBLEMS = ("se2", "se3")
PLANNERS = ("spars", "spars2", "prm", "rrtconnect")


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def lines(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


def main():
    out, time_limit = sys.argv[1], float(sys.argv[2])
    rows, speedups, notes = [], {}, []
    for problem in PROBLEMS:
        ours = lines(f"{out}/{problem}-ours.jsonl")
        theirs = lines(f"{out}/{problem}-ompl.jsonl")
        for report in ours:
            if report["delta"] <= 0:
                sys.exit("Error: bad report")
        runs = [r for report in ours for r in report["runs"]]
        mine = {
            "problem": problem,
            "planner": "pathmodes",
            "time_s": median([r["roadmap_s"] for r in runs]),
            "vertices": median([r["vertices"] for r in runs]),
            "first_path_s": median([r["first_path_s"] for r in runs]),
            "length": median([r["best_mode_length"] for r in runs]),
        }
        if not all(r["roadmap_converged"] for r in runs):
            notes.append(f"{problem}: our roadmap hit the time limit in some runs")
        rows.append(mine)
        for planner in PLANNERS:
            mine_runs = [t for t in theirs if t["planner"] == planner]
            if not mine_runs:
                continue
            row = {
                "problem": problem,
                "planner": planner,
                "time_s": median([t["time_s"] for t in mine_runs]),
                "vertices": median([t["vertices"] for t in mine_runs]),
                "first_path_s": median([t["first_path_s"] for t in mine_runs]),
                "length": median([t["length"] for t in mine_runs]),
            }
            rows.append(row)
            if row["time_s"] is not None:
                unconverged = sum(not t["roadmap_converged"] for t in mine_runs)
                if unconverged:
                    notes.append(
                        f"{problem} {planner}: {unconverged} of {len(mine_runs)} runs did not "
                        f"reach M failures in {time_limit:g} s (time_s is a lower bound)"
                    )
                if mine["time_s"]:
                    speedups[f"{problem}_{planner}_roadmap"] = row["time_s"] / mine["time_s"]
            if row["first_path_s"] is not None and mine["first_path_s"]:
                speedups[f"{problem}_{planner}_first_path"] = (
                    row["first_path_s"] / mine["first_path_s"]
                )

    def cell(value, digits=4):
        return "-" if value is None else f"{value:.{digits}g}"

    def ratio(a, b):
        return "-" if a is None or b is None or b == 0 else f"{a / b:.3g}"

    print(
        f"{'problem':<8}{'planner':<11}{'roadmap s':>11}{'vertices':>10}{'first path s':>14}"
        f"{'length':>9} | ours/theirs: {'roadmap':>9}{'vertices':>10}{'first path':>12}{'length':>9}"
    )
    for row in rows:
        mine = next(r for r in rows if r["problem"] == row["problem"] and r["planner"] == "pathmodes")
        theirs = row["planner"] != "pathmodes"
        print(
            f"{row['problem']:<8}{row['planner']:<11}{cell(row['time_s']):>11}"
            f"{cell(row['vertices']):>10}{cell(row['first_path_s']):>14}{cell(row['length']):>9} | "
            + (
                f"{'':13}{ratio(mine['time_s'], row['time_s']):>9}"
                f"{ratio(mine['vertices'], row['vertices']):>10}"
                f"{ratio(mine['first_path_s'], row['first_path_s']):>12}"
                f"{ratio(mine['length'], row['length']):>9}"
                if theirs
                else ""
            )
        )
    for note in notes:
        print("note:", note)
    print("speedups (their time / our time):", json.dumps(speedups, indent=1, sort_keys=True))
    if len(sys.argv) > 3:
        with open(sys.argv[3], "w") as f:
            json.dump({"rows": rows, "speedups": speedups}, f, indent=2)
            f.write("\n")


main()
