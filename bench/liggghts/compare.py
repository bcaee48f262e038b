#!/usr/bin/env python3
"""hotbed DEM against LIGGGHTS, side by side, on the same bed and the same number of steps.

Runs the LIGGGHTS deck in.settle (the paper's H0/W = 0.5 bed: 37,225 spheres of 0.995 mm on a 1 mm
simple-cubic lattice with a 2 um horizontal jitter, box 0.08 x 0.01 x 0.2 m with six walls,
Hertz + tangential history, E = 5e5 Pa, nu = 0.45, e = 0.6, mu = 0.3, dt = 1e-5 s) and
`hotbed bench dem --steps N --threads T --format json` (the same scene, built by hotbed's own
lattice, which reproduces the deck's initial positions bit for bit), interleaved: every round runs
LIGGGHTS serial, hotbed on 1 thread, LIGGGHTS on 2 MPI ranks and hotbed on 2 threads, one after
the other (A B A B ...), so that a change of the machine's load falls on all four alike. It prints
the three ratios of docs/performance.md as the median over the rounds, with their range:

  hotbed 1 thread / LIGGGHTS serial, hotbed 2 threads / hotbed 1 thread,
  hotbed 2 threads / LIGGGHTS 2 ranks,

each on a wall-clock basis (particle-steps per second of the timed loop) and on a CPU-time basis
(particle-steps per CPU second of the timed loop, all threads or ranks counted: on a loaded
machine the fairer figure for the 1-core ratio; for 2 against 1 it is the parallel efficiency, 1
at best, and the wall ratio is the speed-up).

LIGGGHTS prints "Loop time of X on P procs for N steps with M atoms"; its throughput is M*N/X
(wall clock of the timed loop only, like hotbed's). Its CPU time is the process CPU time (user +
system of all ranks, getrusage) minus that of a 0-step run (the set-up), measured once per rank
count before the rounds.

Runs on a clean Debian machine after `apt-get install -y liggghts openmpi-bin` (python3 standard
library only).

  bench/liggghts/compare.py                          # 3 rounds of 2000 steps, all three ratios
  bench/liggghts/compare.py --rounds 5 --steps 20000 --format json
  bench/liggghts/compare.py --only serial            # LIGGGHTS serial against hotbed 1 thread only
  bench/liggghts/compare.py --jitter 0               # the perfect lattice (columns, coordination ~2)
  bench/liggghts/compare.py --passive                # on a loaded machine: waiting threads/ranks sleep

If `hotbed bench dem` is not there (not built yet), the standalone build of the same benchmark,
hotbed_bench_dem (bench/bench_dem_main), is used when found (its threads set by OMP_NUM_THREADS),
and the output says so.

Exit codes: 0 every run ran; 2 a program or the deck is missing / a run failed (a clear message
says which; the figures that could be measured are still printed).
"""
import argparse
import json
import statistics
import os
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
LOOP_RE = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")


def find_deck(explicit):
    """The deck given with --deck, else the one in this folder (bench/liggghts/in.settle)."""
    if explicit:
        return explicit
    return os.path.join(HERE, "in.settle")


def find_hotbed(explicit):
    if explicit:
        return explicit if os.path.isfile(explicit) else None
    for cand in sorted(os.listdir(REPO)):
        p = os.path.join(REPO, cand, "hotbed")
        if cand.startswith("build") and os.path.isfile(p) and os.access(p, os.X_OK):
            return p
    return shutil.which("hotbed")


def find_standalone(explicit):
    """bench/bench_dem_main: hotbed_bench_dem, the same benchmark code without the rest of hotbed."""
    if explicit:
        return explicit if os.path.isfile(explicit) else None
    for cand in sorted(os.listdir(REPO)):
        p = os.path.join(REPO, cand, "hotbed_bench_dem")
        if cand.startswith("build") and os.path.isfile(p) and os.access(p, os.X_OK):
            return p
    return shutil.which("hotbed_bench_dem")


def timed_run(cmd, cwd):
    """Run cmd; return (returncode, stdout, stderr, wall seconds, cpu seconds of the child)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wall = time.monotonic() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return p.returncode, p.stdout, p.stderr, wall, cpu


def liggghts_command(args, deck, steps, tag, np_):
    cmd = [shutil.which("liggghts"), "-in", deck, "-var", "nsteps", str(steps), "-var", "tag", tag, "-log", "log." + tag]
    if args.jitter > 0:
        cmd += ["-var", "jitter", repr(args.jitter)]
    if np_ > 1:
        cmd = [shutil.which("mpirun"), "-np", str(np_), "--allow-run-as-root", "--oversubscribe"] + cmd
    return cmd


def liggghts_setup_cpu(args, deck, work, np_):
    """CPU seconds of a 0-step run (MPI start, lattice, lists): subtracted from every real run."""
    rc0, _, _, _, cpu0 = timed_run(liggghts_command(args, deck, 0, "S%d" % np_, np_), work)
    return cpu0 if rc0 == 0 else None


def run_liggghts(args, deck, work, np_=1, setup_cpu=None):
    if not shutil.which("liggghts"):
        return {"error": "liggghts not found on PATH (Debian: apt-get install -y liggghts)"}
    if np_ > 1 and not shutil.which("mpirun"):
        return {"error": "%d ranks need mpirun (Debian: apt-get install -y openmpi-bin)" % np_}
    rc0, cpu0 = (0, setup_cpu) if setup_cpu is not None else (1, 0.0)
    cmd = liggghts_command(args, deck, args.steps, "B", np_)
    rc, out, err, wall, cpu = timed_run(cmd, work)
    log = ""
    if os.path.isfile(os.path.join(work, "log.B")):
        log = open(os.path.join(work, "log.B")).read()
    loops = [m for m in LOOP_RE.finditer(log or out) if int(m.group(3)) > 0]
    if rc != 0 or not loops:
        tail = "\n".join((err or out).strip().splitlines()[-5:])
        return {"error": "liggghts failed (exit %d) in %s: %s" % (rc, work, tail)}
    m = loops[0]
    loop_s, procs, steps, atoms = float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))
    loop_cpu = cpu - cpu0 if rc0 == 0 else cpu
    res = {"command": " ".join(cmd), "loop_time_s": loop_s, "procs": procs, "steps": steps, "atoms": atoms,
           "particle_steps_per_s": atoms * steps / loop_s, "process_wall_s": wall, "process_cpu_s": cpu,
           "setup_cpu_s": cpu0 if rc0 == 0 else None, "loop_cpu_s": loop_cpu,
           "particle_steps_per_cpu_s": atoms * steps / loop_cpu if loop_cpu > 0 else None}
    # Mean coordination of the final state (the deck's post-run "run 0" prints c_cavg).
    post = log.split("# ---- post-run diagnostics")[-1] if log else ""
    rows = re.findall(r"^\s*%d\s+%d\s+(\S+)\s+(\S+)\s+(\S+)\s+(\S+)" % (steps, atoms), post, re.M)
    if rows:
        res["coordination"] = float(rows[-1][3])
        res["bed_top_centre_m"] = float(rows[-1][2])
    return res


def run_standalone(args, exe, work, why, threads=1):
    """Fallback: hotbed_bench_dem STEPS JITTER (text output: 'particle_steps_per_s = X', ...)."""
    cmd = [exe, str(args.steps), repr(args.jitter)]
    os.environ["OMP_NUM_THREADS"] = str(threads)
    rc, out, err, wall, cpu = timed_run(cmd, work)
    del os.environ["OMP_NUM_THREADS"]
    if rc != 0:
        return {"error": "'%s' failed (exit %d): %s" % (" ".join(cmd), rc, err.strip()[-400:])}
    num = r"([0-9.eE+-]+)"
    m = re.search(r"particle_steps_per_s = " + num, out)
    if not m:
        return {"error": "'%s' printed no 'particle_steps_per_s = ...'" % " ".join(cmd)}
    res = {"command": " ".join(cmd), "note": why + "; used the standalone benchmark hotbed_bench_dem (same code)",
           "particle_steps_per_s": float(m.group(1)), "process_wall_s": wall, "process_cpu_s": cpu}
    m = re.search(num + r" particle-steps per CPU second", out)
    if m:
        res["particle_steps_per_cpu_s"] = float(m.group(1))
    m = re.search(r"mean coordination = " + num, out)
    if m:
        res["coordination"] = float(m.group(1))
    return res


def run_hotbed(args, exe, work, threads=1):
    standalone = find_standalone(args.hotbed_bench)
    if not exe:
        why = "hotbed executable not found"
        if standalone:
            return run_standalone(args, standalone, work, why, threads)
        return {"error": why + " (build it: cmake -S . -B build && cmake --build build --target hotbed; "
                               "or pass --hotbed PATH)"}
    rc, out, err, _, _ = timed_run([exe, "bench", "dem", "--help"], work)
    if rc != 0 or "--steps" not in out:
        why = "'%s bench dem' is not available in this build" % exe
        if standalone:
            return run_standalone(args, standalone, work, why, threads)
        return {"error": why + ": the DEM benchmark subcommand has not been built yet (or pass --hotbed PATH)"}
    cmd = [exe, "bench", "dem", "--steps", str(args.steps), "--format", "json"]
    if "--jitter" in out:
        cmd += ["--jitter", repr(args.jitter)]
    elif args.jitter != 2e-6:
        return {"error": "this 'hotbed bench dem' has no --jitter option; it always uses 2e-6 m"}
    if "--threads" in out:
        cmd += ["--threads", str(threads)]
    elif threads != 1:
        return {"error": "this 'hotbed bench dem' has no --threads option (it runs on one thread)"}
    rc, out, err, wall, cpu = timed_run(cmd, work)
    if rc != 0:
        return {"error": "'%s' failed (exit %d): %s" % (" ".join(cmd), rc, err.strip()[-400:])}
    try:
        j = json.loads(out)
    except ValueError as e:
        return {"error": "'%s' did not print one JSON object: %s" % (" ".join(cmd), e)}
    pss = j.get("particle_steps_per_s")
    if not isinstance(pss, (int, float)) or pss <= 0:
        return {"error": "'%s' printed no positive particle_steps_per_s" % " ".join(cmd)}
    res = {"command": " ".join(cmd), "particle_steps_per_s": float(pss), "process_wall_s": wall,
           "process_cpu_s": cpu, "report": j}
    n, steps = j.get("particles"), j.get("steps", args.steps)
    if isinstance(j.get("particle_steps_per_cpu_s"), (int, float)):
        res["particle_steps_per_cpu_s"] = float(j["particle_steps_per_cpu_s"])  # CPU time of the timed loop
    elif isinstance(n, (int, float)) and cpu > 0:
        res["particle_steps_per_cpu_s"] = n * steps / cpu
    for key in ("coordination", "mean_coordination", "coordination_number"):
        if isinstance(j.get(key), (int, float)):
            res["coordination"] = float(j[key])
            break
    return res


CONFIGS = {  # name: (code, threads or ranks)
    "liggghts_serial": ("liggghts", 1),
    "hotbed_1_thread": ("hotbed", 1),
    "liggghts_2_ranks": ("liggghts", 2),
    "hotbed_2_threads": ("hotbed", 2),
}
RATIOS = [  # name, numerator, denominator, meaning
    ("hotbed_1_thread_over_liggghts_serial", "hotbed_1_thread", "liggghts_serial", "1 core: hotbed / LIGGGHTS serial"),
    ("hotbed_2_threads_over_1_thread", "hotbed_2_threads", "hotbed_1_thread", "hotbed 2 threads / 1 thread"),
    ("hotbed_2_threads_over_liggghts_2_ranks", "hotbed_2_threads", "liggghts_2_ranks", "2 cores: hotbed 2 threads / LIGGGHTS 2 ranks"),
]


def summary(values):
    """Median and range of a list of numbers (None when empty)."""
    v = [x for x in values if isinstance(x, (int, float))]
    if not v:
        return None
    return {"median": statistics.median(v), "min": min(v), "max": max(v), "n": len(v)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--steps", type=int, default=2000, help="DEM steps of dt = 1e-5 s for every run (default 2000)")
    ap.add_argument("--rounds", type=int, default=3, help="interleaved rounds; the ratios are medians over them (default 3)")
    ap.add_argument("--only", choices=["all", "serial", "parallel"], default="all",
                    help="all four runs per round (default), only the serial pair, or only the 2-core pair and hotbed 1 thread")
    ap.add_argument("--jitter", type=float, default=2e-6, help="lattice jitter in m (default 2e-6; 0 = perfect lattice)")
    ap.add_argument("--hotbed", default="", help="path of the hotbed executable (default: build*/hotbed, then PATH)")
    ap.add_argument("--hotbed-bench", default="", help="fallback when 'hotbed bench dem' is missing: the standalone hotbed_bench_dem (default: build*/hotbed_bench_dem)")
    ap.add_argument("--deck", default="", help="LIGGGHTS deck (default: bench/liggghts/in.settle)")
    ap.add_argument("--format", choices=["text", "json"], default="text", help="stdout: a text table (default) or one JSON object")
    ap.add_argument("--json-out", default="compare.json", help="also write the JSON result here (default compare.json; '' = no file)")
    ap.add_argument("--keep", action="store_true", help="keep the LIGGGHTS work directory (logs, final dump)")
    ap.add_argument("--passive", action="store_true",
                    help="waiting threads and ranks sleep instead of spinning (OMP_WAIT_POLICY=passive for hotbed, "
                         "OMPI_MCA_mpi_yield_when_idle=1 for mpirun): for a loaded machine, where a spinning waiter "
                         "burns the time slice its partner needs")
    args = ap.parse_args()
    if args.passive:
        os.environ["OMP_WAIT_POLICY"] = "passive"
        os.environ["OMPI_MCA_mpi_yield_when_idle"] = "1"
    if args.steps < 1:
        ap.error("--steps must be >= 1 (got %d)" % args.steps)
    if args.rounds < 1:
        ap.error("--rounds must be >= 1 (got %d)" % args.rounds)

    deck = os.path.abspath(find_deck(args.deck))
    if not os.path.isfile(deck):
        print("compare.py: LIGGGHTS deck not found: %s (pass --deck)" % deck, file=sys.stderr)
        return 2
    hotbed = find_hotbed(args.hotbed)
    hotbed = os.path.abspath(hotbed) if hotbed else None
    names = {"all": list(CONFIGS), "serial": ["liggghts_serial", "hotbed_1_thread"],
             "parallel": ["hotbed_1_thread", "liggghts_2_ranks", "hotbed_2_threads"]}[args.only]
    work = tempfile.mkdtemp(prefix="hotbed-liggghts-")
    runs = {name: [] for name in names}
    loads = [os.getloadavg()[0]]
    try:
        setup = {}
        if shutil.which("liggghts"):
            for name in names:
                code, np_ = CONFIGS[name]
                if code == "liggghts" and np_ not in setup and (np_ == 1 or shutil.which("mpirun")):
                    setup[np_] = liggghts_setup_cpu(args, deck, work, np_)
        for r in range(args.rounds):
            for name in names:
                code, k = CONFIGS[name]
                res = run_liggghts(args, deck, work, k, setup.get(k)) if code == "liggghts" else run_hotbed(args, hotbed, work, k)
                res["round"] = r + 1
                res["load_average_1min_after"] = os.getloadavg()[0]
                loads.append(res["load_average_1min_after"])
                runs[name].append(res)
                print("round %d/%d %-17s %s" % (r + 1, args.rounds, name, res.get("error") or "%.4g particle-steps/s, %s per CPU s" % (
                    res["particle_steps_per_s"], "%.4g" % res["particle_steps_per_cpu_s"] if res.get("particle_steps_per_cpu_s") else "?")),
                      file=sys.stderr)
    finally:
        if not args.keep:
            shutil.rmtree(work, ignore_errors=True)

    ok = all("error" not in x for v in runs.values() for x in v)
    result = {"name": "dem_vs_liggghts", "steps": args.steps, "rounds": args.rounds, "jitter_m": args.jitter, "deck": deck,
              "waiting": "passive (sleep)" if args.passive else "default (spin, then sleep)",
              "order_in_each_round": names, "cpus": os.cpu_count(),
              "load_average_1min": {"before": loads[0], "during": summary(loads[1:])},
              "runs": runs, "throughput": {}, "ratios": {}}
    for name in names:
        result["throughput"][name] = {
            "wall": summary([x.get("particle_steps_per_s") for x in runs[name] if "error" not in x]),
            "cpu": summary([x.get("particle_steps_per_cpu_s") for x in runs[name] if "error" not in x])}
    for key, num, den, meaning in RATIOS:
        if num not in runs or den not in runs:
            continue
        per = {"wall": [], "cpu": []}
        for a, b in zip(runs[num], runs[den]):  # the same round
            if "error" in a or "error" in b:
                continue
            per["wall"].append(a["particle_steps_per_s"] / b["particle_steps_per_s"])
            if a.get("particle_steps_per_cpu_s") and b.get("particle_steps_per_cpu_s"):
                per["cpu"].append(a["particle_steps_per_cpu_s"] / b["particle_steps_per_cpu_s"])
        result["ratios"][key] = {"meaning": meaning, "wall": summary(per["wall"]), "cpu": summary(per["cpu"]),
                                 "per_round_wall": per["wall"], "per_round_cpu": per["cpu"]}
    if args.keep:
        result["work_dir"] = work

    ld = result["load_average_1min"]
    lines = ["DEM throughput, %d rounds of %d steps of dt = 1e-5 s, jitter %g m, %d CPUs, waiting %s; load average %.1f before, %s during"
             % (args.rounds, args.steps, args.jitter, result["cpus"], result["waiting"], ld["before"],
                "%.1f-%.1f" % (ld["during"]["min"], ld["during"]["max"]) if ld["during"] else "?")]
    lines.append("  %-18s %28s %28s" % ("run", "particle-steps/s (wall)", "per CPU second"))
    fmt = lambda s: "%.4g [%.4g, %.4g]" % (s["median"], s["min"], s["max"]) if s else "-"
    for name in names:
        errs = [x["error"] for x in runs[name] if "error" in x]
        if errs:
            lines.append("  %-18s unavailable: %s" % (name, errs[0]))
            continue
        t = result["throughput"][name]
        lines.append("  %-18s %28s %28s" % (name, fmt(t["wall"]), fmt(t["cpu"])))
    lines.append("  ratios, median over rounds [min, max]:")
    for key, _, _, meaning in RATIOS:
        if key in result["ratios"]:
            q = result["ratios"][key]
            lines.append("    %-46s wall %-22s CPU %s" % (meaning, fmt(q["wall"]), fmt(q["cpu"])))
    text = "\n".join(lines)
    if args.format == "json":
        print(json.dumps(result, indent=2))
        print(text, file=sys.stderr)
    else:
        print(text)
    if args.json_out:
        tmp = args.json_out + ".tmp-%d" % os.getpid()
        with open(tmp, "w") as f:
            json.dump(result, f, indent=2)
            f.write("\n")
        os.replace(tmp, args.json_out)
    return 0 if ok else 2


if __name__ == "__main__":
    sys.exit(main())
