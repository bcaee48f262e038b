#!/usr/bin/env python3
"""Cost per particle-step of the DEM against the number of particles (docs/performance.md, "Scaling").

Runs `hotbed bench dem --particles N --steps S --threads T --format json` for each N (the paper's
bed widened in x at the same lattice, depth and fill height, so every N is the same bed, longer),
writes a CSV table (N, CPU and wall seconds per particle-step, peak RSS per particle) and draws
it with gnuplot. Every N runs the same steps, so the beds are at the same stage of their fall.

  bench/scaling.py --hotbed build/hotbed                    # N = 1e4 .. 1e6, 500 steps, 1 thread
  bench/scaling.py --particles 10000,100000 --steps 200 --threads 2 --out /tmp/scaling

Exit codes: 0 done; 2 hotbed missing, a bad option or a run failed (the message says which).
"""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--hotbed", default=os.path.join(REPO, "build", "hotbed"), help="hotbed executable (default build/hotbed)")
    ap.add_argument("--particles", default="10000,30000,100000,300000,1000000", help="comma-separated particle counts")
    ap.add_argument("--steps", type=int, default=500, help="steps of every run (default 500)")
    ap.add_argument("--threads", type=int, default=1, help="hotbed threads (default 1)")
    ap.add_argument("--out", default=os.path.join(REPO, "docs", "figures", "performance"),
                    help="directory of scaling.csv and scaling.png (default docs/figures/performance)")
    args = ap.parse_args()
    try:
        counts = [int(float(x)) for x in args.particles.split(",") if x.strip()]
    except ValueError:
        ap.error("--particles '%s': must be comma-separated integers, e.g. 10000,100000" % args.particles)
    if not counts or min(counts) < 100:
        ap.error("--particles '%s': every count must be >= 100" % args.particles)
    if args.steps < 1:
        ap.error("--steps %d: must be >= 1" % args.steps)
    if not (os.path.isfile(args.hotbed) and os.access(args.hotbed, os.X_OK)):
        print("scaling.py: hotbed executable not found: %s (build it, or pass --hotbed)" % args.hotbed, file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for n in counts:
        cmd = [args.hotbed, "bench", "dem", "--particles", str(n), "--steps", str(args.steps), "--segment", str(args.steps),
               "--threads", str(args.threads), "--format", "json"]
        load = os.getloadavg()[0]
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        if p.returncode != 0:
            print("scaling.py: '%s' failed (exit %d): %s" % (" ".join(cmd), p.returncode, p.stderr.strip()[-400:]), file=sys.stderr)
            return 2
        j = json.loads(p.stdout)
        row = {"particles": j["particles"], "steps": j["steps"], "threads": j["threads"],
               "cpu_ns_per_particle_step": 1e9 * j["cpu_s_per_particle_step"],
               "wall_ns_per_particle_step": 1e9 * j["wall_s_per_particle_step"],
               "peak_rss_bytes_per_particle": j["peak_rss_bytes_per_particle"], "coordination": j["coordination"],
               "load_average_1min_before": load}
        rows.append(row)
        print("N = %8d: %.1f ns CPU, %.1f ns wall per particle-step, %.0f bytes per particle (peak RSS), load %.1f"
              % (row["particles"], row["cpu_ns_per_particle_step"], row["wall_ns_per_particle_step"],
                 row["peak_rss_bytes_per_particle"], load), file=sys.stderr)
    table = os.path.join(args.out, "scaling.csv")
    tmp = table + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, table)
    if not shutil.which("gnuplot"):
        print("scaling.py: warning: gnuplot not found, %s written, no figure" % table, file=sys.stderr)
        return 0
    png = os.path.join(args.out, "scaling.png")
    ref = sorted(r["cpu_ns_per_particle_step"] for r in rows)[len(rows) // 2]  # the median N's
    script = """set terminal pngcairo size 900,560 noenhanced
set output '{png}.tmp'
set datafile separator ','
set logscale x
set xlabel 'particles N (the paper bed widened in x)'
set ylabel 'ns per particle-step'
set y2label 'peak RSS per particle [bytes]'
set ytics nomirror
set y2tics
set yrange [0:*]
set y2range [0:*]
set key top left
set title 'hotbed bench dem: {steps} steps, {threads} thread(s)'
plot '{csv}' using 1:4 skip 1 with linespoints lw 2 title 'CPU time per particle-step', \\
     '{csv}' using 1:5 skip 1 with linespoints lw 2 title 'wall time per particle-step', \\
     {lo} title '+-20% of the median CPU cost' dt 2 lc 'gray', {hi} notitle dt 2 lc 'gray', \\
     '{csv}' using 1:6 skip 1 axes x1y2 with linespoints lw 2 title 'peak RSS / N (right axis)'
""".format(png=png, csv=table, steps=args.steps, threads=args.threads, lo=0.8 * ref, hi=1.2 * ref)
    p = subprocess.run(["gnuplot"], input=script, text=True, stderr=subprocess.PIPE)
    if p.returncode != 0:
        print("scaling.py: warning: gnuplot failed: %s" % p.stderr.strip()[-300:], file=sys.stderr)
        return 0
    os.replace(png + ".tmp", png)
    print("wrote %s and %s" % (table, png), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
