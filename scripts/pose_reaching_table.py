#!/usr/bin/env python3
"""The pose-reaching table: per arm, every solver's solve rate and query times from
OUT/<robot>/sweep_timing.csv (scripts/pose_reaching.sh), beside TRAC-IK's published figures.
Usage: pose_reaching_table.py OUT ROBOT..."""
import csv
import sys
from pathlib import Path

# TRAC-IK's README (its machine, its URDFs, 10 000 samples): solve rate in %; mean times were
# published per arm in the range 1.8-4.2 ms (KDL) and 0.23-0.37 ms (TRAC-IK).
PUBLISHED = {
    "kuka_lwr": ("KUKA LWR 4+", 68.2, 99.98),
    "kuka_iiwa14": ("KUKA LBR iiwa 14 R820", 38.1, 99.92),
    "franka_panda": ("Franka Emika Panda", 62.0, 99.88),
    "ur5e": ("UR5 (ikbench: UR5e)", 16.5, 99.17),
}


def us(row, key):
    v = row.get(key, "")
    return f"{float(v) * 1e6:.1f}" if v not in ("", "null", "nan") else "-"


def table(out: Path, robot: str) -> str:
    rows = list(csv.DictReader(open(out / robot / "sweep_timing.csv")))
    rows.sort(key=lambda r: (-float(r["solve_rate"]), float(r["mean_query_time_s"])))
    name, kdl, trac = PUBLISHED.get(robot, (robot, None, None))
    lines = [f"### {name}", "",
             "| solver | solved [%] | mean, all queries [µs] | total / solved [µs] | median solved [µs] | p99 solved [µs] | iterations | restarts |",
             "|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['solver']} | {100 * float(r['solve_rate']):.2f} | {us(r, 'mean_query_time_s')} | "
                     f"{us(r, 'mean_time_per_solved_s')} | {us(r, 'median_solved_query_time_s')} | "
                     f"{us(r, 'p99_solved_query_time_s')} | {float(r['mean_query_iterations']):.1f} | "
                     f"{float(r['mean_query_restarts']):.2f} |")
    if kdl is not None:
        lines.append(f"| *published: KDL NR_JL* | *{kdl}* | *1800-4200 (range over arms)* | | | | | |")
        lines.append(f"| *published: TRAC-IK* | *{trac}* | *230-370 (range over arms)* | | | | | |")
    return "\n".join(lines) + "\n"


def main() -> int:
    if len(sys.argv) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    out = Path(sys.argv[1])
    print("## Pose reaching (TRAC-IK's protocol: 10 000 queries, 1e-5 per axis, 5 ms)\n")
    for robot in sys.argv[2:]:
        print(table(out, robot))
    return 0


if __name__ == "__main__":
    sys.exit(main())
