#!/usr/bin/python3
"""Error against run time: scene x neighbor mode x resolution through the full drying schedule.

    tools/bench_drying.py [--quick | --full | --scaling] [--out DIR] [--jobs N] [--lmp PATH]
                          [--only SUBSTRING] [--plots-only]

Every run is one of the drying examples (examples/drying/in.drying_sevencell for clusters of
real cells, in.drying_unitcell for clusters of unit cells) with -var rings (scene size),
-var resolution (particle spacing relative to the seed's; h, law lengths, time step, steps per
stage and damping follow, see the inputs) and -var neighbor_mode aps|cll|verlet|fn; the physics
is the examples' calibrated one, unchanged. Each run gets its own folder under DIR/runs.

Recorded per run (DIR/bench_drying.csv): particles, ranks, steps, LAMMPS loop time and its
breakdown (Pair, Bond, Neigh, Comm, Modify, Other), time per particle-step, memory per particle,
the wall time of every stage, and the error of A/A0, D/D0, P/P0, R/R0 at every stage against
  - the reference: the finest seven-cell run with the binned Verlet list, and
  - the seed's Table 2 seven-cell column;
an error is the largest |ours/reference - 1| over the stages x = 0.8 ... 0.2.
Also DIR/bench_drying_stages.csv (every stage row of every run), DIR/bench_drying.md (tables
and the side-by-side ratios) and the plots DIR/pareto.png (error against run time),
DIR/stage_time.png (wall time per stage) and DIR/figure5.png (the seed's Figure 5: the four
metrics against X/X0, seven cells and unit cell, ours beside the seed's).

Matrices:
  --quick    coarse resolution only plus the default seven-cell Verlet run as reference (a few
             minutes; CI smoke use: tests/CMakeLists.txt runs it as bench:drying_quick)
  --full     (default) seven cells and unit cell at coarse (1.5), default (1) and fine (0.67)
             spacing in every mode (APS not at fine: O(N^2)), and clusters of 19 and 91 real
             cells and of 7 and 19 unit cells with the Verlet list and FN; about 1 h on 2 cores
  --scaling  tissue scale: free patches of 127, 721 and 4921 real cells and of 19, 127 and
             721 unit cells (133, 889 and 5047 real cells; the largest 1.2 cm^2) through the
             full schedule with SHORT capped stages (SCALING_STAGE_STEPS), FN, 1 and 2 ranks, the
             middle size also on 3 (oversubscribed: a check); cost per real cell and step,
             parallel efficiency, memory per particle, peak memory per rank
--jobs N runs N single-rank runs at a time (default 1: timings on an otherwise idle machine).
--check exits with status 1 unless the physics holds (timings are never checked): no run leaks a
particle, the neighbor modes of one scene and resolution give the same stage metrics (relative
1e-3), so do 2 and 3 ranks against 1 (--scaling), and every unit-cell run is within 5 % of the
reference at every stage.
"""
import argparse
import concurrent.futures
import csv
import math
import os
import re
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLES = os.path.join(REPO, "examples")
METRICS = ["A/A0", "D/D0", "P/P0", "R/R0"]
# the seed's Table 2 (X/X0 -> A/A0, D/D0, P/P0, R/R0); D is the seed's Feret diameter
SEED_SEVEN = {1.0: (1, 1, 1, 1), 0.8: (0.9363, 0.9676, 0.9731, 0.9885),
              0.6: (0.8594, 0.9270, 0.9403, 0.9720), 0.4: (0.7251, 0.8516, 0.9027, 0.8900),
              0.2: (0.6091, 0.8301, 0.8811, 0.8876)}
SEED_UNIT = {1.0: (1, 1, 1, 1), 0.8: (0.9408, 0.9699, 0.9699, 1.0001),
             0.6: (0.8725, 0.9341, 0.9340, 1.0001), 0.4: (0.7956, 0.8910, 0.8953, 0.9926),
             0.2: (0.7619, 0.8728, 0.8729, 0.9999)}
RESOLUTIONS = {"coarse": 1.5, "default": 1.0, "fine": 0.67}
MODES = ["aps", "cll", "verlet", "fn"]
# --scaling: every stage SCALING_STAGE_STEPS steps (4 ramp increments at the checks, the rest
# relaxation; capped, not converged): the cost per step of drying patches of every size, not
# relaxed metrics; one FIRE control per patch as in the tissue examples, a dump frame per stage
SCALING_STAGE_STEPS = 200
SCALING_DT = {"real": 0.011, "unit": 0.0184}    # us, the drying inputs' time steps at resolution 1
# patch sizes (rings): 127 real cells / 19 unit cells up to the 1 cm^2 tissue (4921 real cells,
# 721 unit cells = 5047 real cells: 1.2 cm^2 of cells at their packing, the outlines through the
# boundary centroids 1.19 and 1.12 cm^2)
SCALING_RINGS = {"real": (6, 15, 40), "unit": (2, 6, 15)}


def scaling_vars(kind):
    stage = f"{SCALING_STAGE_STEPS * SCALING_DT[kind]:.4f}"
    return {"ramp": "4", "stage_time": stage, "dump_every": stage, "relax_parts": "all"}
# names of a run's settings that are fix plantcell/drying keywords: they go to the inputs as one
# -var drying "keyword value ..." (appended to the fix, so they override its values); the other
# names are input variables (-var NAME VALUE)
DRYING_KEYWORDS = {"schedule", "solids", "contraction", "stiffening", "thickness", "ramp",
                   "ke_tol", "area_tol", "max_steps", "every", "virial_correction"}
GNU_TIME = "/usr/bin/time"    # Debian package time: the peak memory of a run


# the unit cell with a coarser effective wall: 126 wall particles (10.8 um apart, the fluid
# 8.9 um) at 0.95 x its own wall-spring limit (0.01494 us), uncalibrated (the 252-wall laws)
COARSE_WALL = ("126 wall", {"nwall": "126", "dt": "0.014"})


class Run:
    def __init__(self, kind, rings, mode, res, ranks=1, extra=None, variant=None):
        self.kind, self.rings, self.mode, self.res, self.ranks = kind, rings, mode, res, ranks
        self.extra = extra or {}    # shortened schedules (--scaling): no errors
        self.variant = variant      # (name, -var overrides): a model variant, with errors
        self.cells = 1 + 3 * rings * (rings + 1)
        self.real_cells = self.cells * (7 if kind == "unit" else 1)

    @property
    def scene(self):
        suffix = f" ({self.variant[0]})" if self.variant else ""
        if self.kind == "unit":
            return ("unit cell" if self.rings == 0 else f"{self.cells} unit cells") + suffix
        return ("seven cells" if self.rings == 1 else f"{self.cells} cells") + suffix

    @property
    def settings(self):
        """everything but the ranks: runs that must give the same rows"""
        return (self.kind, self.rings, self.mode, self.res, tuple(sorted(self.extra.items())),
                self.variant[0] if self.variant else None)

    @property
    def label(self):
        short = "x".join(f"{k}{v}" for k, v in sorted({**self.extra,
                                                       **(self.variant[1] if self.variant else {})}.items()))
        return (f"{self.kind}_r{self.rings}_{self.mode}_{self.res}_np{self.ranks}"
                + (f"_{short}" if short else ""))

    @property
    def input(self):
        return os.path.join(EXAMPLES, "drying",
                            "in.drying_unitcell" if self.kind == "unit" else "in.drying_sevencell")

    @property
    def csv_name(self):
        return "drying_unitcell.csv" if self.kind == "unit" else "drying_sevencell.csv"


def matrix(name):
    runs = []
    if name == "quick":
        for kind in ("real", "unit"):
            runs += [Run(kind, 1 if kind == "real" else 0, m, "coarse") for m in MODES]
        runs.append(Run("real", 1, "verlet", "default"))    # the reference of the quick matrix
    elif name == "full":
        for kind in ("real", "unit"):
            rings = 1 if kind == "real" else 0
            for res in RESOLUTIONS:
                runs += [Run(kind, rings, m, res) for m in MODES if not (m == "aps" and res == "fine")]
        for kind, rings in (("real", 2), ("real", 5), ("unit", 1), ("unit", 2)):
            runs += [Run(kind, rings, m, "default") for m in ("verlet", "fn")]
        runs += [Run("unit", 0, m, "default", variant=COARSE_WALL) for m in ("verlet", "fn")]
    elif name == "scaling":
        for kind, sizes in SCALING_RINGS.items():
            for rings in sizes:
                runs += [Run(kind, rings, "fn", "default", ranks, scaling_vars(kind))
                         for ranks in (1, 2)]
            # 3 ranks on 2 cores (oversubscribed): a check of the decomposition, not a timing
            runs.append(Run(kind, sizes[1], "fn", "default", 3, scaling_vars(kind)))
    return runs


def parse_log(text):
    out = {}
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms",
                       text)
    loops = [(float(a), int(b), int(c), int(d)) for a, b, c, d in loops]
    out["loop_s"] = sum(l[0] for l in loops)
    out["steps"] = sum(l[2] for l in loops)
    out["atoms"] = max(l[3] for l in loops) if loops else 0
    for section in ("Pair", "Bond", "Neigh", "Comm", "Output", "Modify", "Other"):
        # the avg column of every run's breakdown ("Other" has only the avg)
        vals = re.findall(rf"^{section}\s+\|\s+(?:[0-9.eE+-]+\s+\|\s+)?([0-9.eE+-]+)\s+\|", text,
                          re.M)
        out[section.lower() + "_s"] = sum(float(v) for v in vals)
    mem = re.findall(r"Per MPI rank memory allocation \(min/avg/max\) = [0-9.]+ \| [0-9.]+ \| "
                     r"([0-9.]+) Mbytes", text)
    out["mem_max_rank_MB"] = max(float(m) for m in mem) if mem else float("nan")
    dt = re.search(r"dt = ([0-9.eE+-]+)", text)
    out["dt"] = float(dt.group(1)) if dt else float("nan")
    return out


def execute(run, out_dir, lmp):
    folder = os.path.join(out_dir, "runs", run.label)
    os.makedirs(folder, exist_ok=True)
    cmd = [lmp, "-in", run.input, "-log", "log.lammps", "-screen", "none",
           "-var", "common", os.path.join(EXAMPLES, "common"),
           "-var", "potentials", os.path.join(REPO, "potentials"),
           "-var", "rings", str(run.rings), "-var", "resolution", str(RESOLUTIONS[run.res]),
           "-var", "neighbor_mode", run.mode]
    cmd += input_variables({**run.extra, **(run.variant[1] if run.variant else {})})
    if run.ranks > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(run.ranks)] + cmd
    if os.path.exists(GNU_TIME):    # peak resident set of the largest process (a rank)
        cmd = [GNU_TIME, "-f", "%M", "-o", "peak_rss_kB.txt"] + cmd
    proc = subprocess.run(cmd, cwd=folder, capture_output=True, text=True, check=False)
    log = os.path.join(folder, "log.lammps")
    text = open(log).read() if os.path.exists(log) else ""
    if proc.returncode != 0 or "ERROR" in text:
        tail = "\n".join((text or proc.stdout + proc.stderr).splitlines()[-15:])
        raise RuntimeError(f"{run.label} failed ({' '.join(cmd)}):\n{tail}")
    return collect(run, out_dir)


def input_variables(settings):
    """-var arguments: input variables as they are, fix plantcell/drying keywords as -var drying"""
    args, keywords = [], []
    for k, v in settings.items():
        if k in DRYING_KEYWORDS:
            keywords += [k, str(v)]
        else:
            args += ["-var", k, str(v)]
    if keywords:
        args += ["-var", "drying", " ".join(keywords)]
    return args


def collect(run, out_dir):
    """the log's timings and the stage rows of a finished run"""
    folder = os.path.join(out_dir, "runs", run.label)
    with open(os.path.join(folder, "log.lammps")) as f:
        result = parse_log(f.read())
    rss = os.path.join(folder, "peak_rss_kB.txt")
    result["peak_rss_MB"] = (float(open(rss).read().split()[-1]) / 1024 if os.path.exists(rss)
                             else float("nan"))
    with open(os.path.join(folder, run.csv_name)) as f:
        result["stages"] = list(csv.DictReader(line for line in f if not line.startswith("#")))
    return result


def stage_error(rows, reference):
    """largest |ours/ref - 1| per metric over the dried stages; reference: x -> 4 values"""
    errs = [0.0] * 4
    for r in rows:
        x = round(float(r["x"]), 6)
        if x >= 1.0 or x not in reference:
            continue
        for i, m in enumerate(METRICS):
            errs[i] = max(errs[i], abs(float(r[m]) / reference[x][i] - 1.0))
    return errs


def rows_as_reference(rows):
    return {round(float(r["x"]), 6): tuple(float(r[m]) for m in METRICS) for r in rows}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    group = ap.add_mutually_exclusive_group()
    group.add_argument("--quick", action="store_true")
    group.add_argument("--full", action="store_true")
    group.add_argument("--scaling", action="store_true")
    ap.add_argument("--out", default=os.path.join(REPO, "build", "bench_drying"))
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--lmp", default=os.path.join(REPO, "build", "lammps", "lmp"))
    ap.add_argument("--only", default="",
                    help="run only the labels containing one of these (comma-separated)")
    ap.add_argument("--check", action="store_true", help="assert the physics (see above)")
    ap.add_argument("--plots-only", action="store_true",
                    help="no runs: tables and plots from DIR/bench_drying.csv's runs folders")
    args = ap.parse_args()
    name = "quick" if args.quick else "scaling" if args.scaling else "full"
    runs = [r for r in matrix(name) if any(o in r.label for o in args.only.split(","))]
    os.makedirs(args.out, exist_ok=True)
    results = {}
    if args.plots_only:
        results = {r.label: collect(r, args.out) for r in runs}
    else:
        # the multi-rank runs alone at the end, the others `jobs` at a time
        serial = [r for r in runs if r.ranks == 1]
        parallel = [r for r in runs if r.ranks > 1]
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            futures = {pool.submit(execute, r, args.out, args.lmp): r for r in serial}
            for fut in concurrent.futures.as_completed(futures):
                r = futures[fut]
                results[r.label] = fut.result()
                print(f"{r.label}: {results[r.label]['loop_s']:.1f} s", flush=True)
        for r in parallel:
            results[r.label] = execute(r, args.out, args.lmp)
            print(f"{r.label}: {results[r.label]['loop_s']:.1f} s", flush=True)
    table = report(name, runs, results, args.out, args.jobs)
    if args.check:
        failures = check(runs, results, table)
        for f in failures:
            print("CHECK FAILED:", f)
        print(f"check: {len(failures)} failure(s)")
        sys.exit(1 if failures else 0)


def check(runs, results, table):
    failures = [f"{r['run']} leaks {r['leaks_max']} particle(s)" for r in table if r["leaks_max"]]
    groups = {}
    for r in runs:
        if not r.extra and r.ranks == 1:
            groups.setdefault((r.kind, r.rings, r.res, r.scene), []).append(r)
    for members in groups.values():
        for other in members[1:]:
            failures += rows_differ(results, members[0], other, METRICS)
    # the same scene and settings on 2 and 3 ranks: the rows of 1 rank (--scaling)
    single = {r.settings: r for r in runs if r.ranks == 1}
    for r in runs:
        one = single.get(r.settings)
        if r.ranks > 1 and one and one.label in results:
            failures += rows_differ(results, one, r, METRICS + ["A_t/A_t0"])
    for row in table:
        if "unit" in row["scene"] and row.get("err_ref_max", 0.0) > 0.05:
            failures.append(f"{row['run']}: {100 * row['err_ref_max']:.2f} % from the reference")
    return failures


def rows_differ(results, base, other, metrics):
    """the stage metrics where run `other` differs from run `base` by more than 1e-3 (relative)"""
    return [f"{other.label} differs from {base.label}: {m} at x = {a['x']}: {b[m]} against {a[m]}"
            for a, b in zip(results[base.label]["stages"], results[other.label]["stages"])
            for m in metrics if abs(float(b[m]) / float(a[m]) - 1.0) > 1e-3]


def report(name, runs, results, out, jobs):
    # reference: the finest seven-cell run with the binned Verlet list
    sevens = [r for r in runs if r.kind == "real" and r.rings == 1 and r.mode == "verlet"
              and not r.extra]
    ref_run = min(sevens, key=lambda r: RESOLUTIONS[r.res]) if sevens else None
    reference = rows_as_reference(results[ref_run.label]["stages"]) if ref_run else None
    table = []
    stage_rows = []
    for r in runs:
        res = results[r.label]
        row = {"run": r.label, "scene": r.scene, "real_cells": r.real_cells, "mode": r.mode,
               "resolution": r.res, "spacing_factor": RESOLUTIONS[r.res], "ranks": r.ranks,
               "atoms": res["atoms"], "steps": res["steps"], "dt_us": res["dt"],
               "loop_s": res["loop_s"]}
        for k in ("pair_s", "bond_s", "neigh_s", "comm_s", "output_s", "modify_s", "other_s"):
            row[k] = res[k]
        row["us_per_particle_step"] = 1e6 * res["loop_s"] * r.ranks / max(1, res["steps"]) / max(
            1, res["atoms"])
        row["us_per_real_cell_step"] = 1e6 * res["loop_s"] / max(1, res["steps"]) / r.real_cells
        row["kB_per_particle"] = 1e3 * res["mem_max_rank_MB"] * r.ranks / max(1, res["atoms"])
        row["peak_rss_MB"] = res["peak_rss_MB"]
        row["stage_walltime_s"] = " ".join(f"{float(s['walltime']):.2f}" for s in res["stages"])
        row["steps_per_stage"] = " ".join(s["steps"] for s in res["stages"])
        row["leaks_max"] = max(int(float(s["leaks"])) for s in res["stages"])
        if not r.extra:
            if reference:
                for m, e in zip(METRICS, stage_error(res["stages"], reference)):
                    row["err_ref_" + m[0]] = e
                row["err_ref_max"] = max(row["err_ref_" + m[0]] for m in METRICS)
            for m, e in zip(METRICS, stage_error(res["stages"], SEED_SEVEN)):
                row["err_seed_" + m[0]] = e
            row["err_seed_max"] = max(row["err_seed_" + m[0]] for m in METRICS)
        table.append(row)
        for s in res["stages"]:
            stage_rows.append({"run": r.label, **s})
    # parallel efficiency t(1 rank) / (ranks x t(ranks)) of the same scene and settings
    single = {r.settings: row for r, row in zip(runs, table) if r.ranks == 1}
    for r, row in zip(runs, table):
        one = single.get(r.settings)
        if one:
            row["parallel_efficiency"] = one["loop_s"] / (r.ranks * row["loop_s"])
    fields = list(dict.fromkeys(k for row in table for k in row))
    with open(os.path.join(out, "bench_drying.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(table)
    sfields = list(dict.fromkeys(k for row in stage_rows for k in row))
    with open(os.path.join(out, "bench_drying_stages.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=sfields)
        w.writeheader()
        w.writerows(stage_rows)
    md = markdown(name, table, ref_run, jobs)
    with open(os.path.join(out, "bench_drying.md"), "w") as f:
        f.write(md)
    print(md)
    plots(name, runs, results, table, reference, ref_run.label if ref_run else "", out)
    return table


def pct(v):
    return "" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{100 * v:.2f}"


def markdown(name, table, ref_run, jobs):
    lines = [f"# Drying benchmark ({name} matrix)", ""]
    uname = os.uname()
    lines.append(f"Machine: {uname.nodename} {uname.machine}, {os.cpu_count()} cores; "
                 f"{jobs} single-rank run(s) at a time. Reference: "
                 f"{ref_run.label if ref_run else 'none'} (errors: largest |ours/ref - 1| over "
                 "x = 0.8 ... 0.2, in %).")
    lines.append("")
    if name == "scaling":
        lines += ["| scene | real cells | atoms | ranks | steps | loop (s) | us per real cell-step "
                  "| parallel efficiency | kB per particle | peak RSS per rank (MB) | Pair % | "
                  "Neigh % | Modify % | Output % |", "|" + "---|" * 14]
        for r in table:
            lines.append(
                f"| {r['scene']} | {r['real_cells']} | {r['atoms']} | {r['ranks']} | {r['steps']} "
                f"| {r['loop_s']:.1f} | {r['us_per_real_cell_step']:.2f} | "
                f"{r.get('parallel_efficiency', float('nan')):.2f} | {r['kB_per_particle']:.2f} | "
                f"{r['peak_rss_MB']:.0f} | {100 * r['pair_s'] / r['loop_s']:.0f} | "
                f"{100 * r['neigh_s'] / r['loop_s']:.1f} | {100 * r['modify_s'] / r['loop_s']:.0f} | "
                f"{100 * r['output_s'] / r['loop_s']:.1f} |")
        return "\n".join(lines) + "\n"
    lines += ["| scene | mode | resolution | atoms | steps | loop (s) | us/particle-step | Neigh % "
              "| err A | err D | err P | err R | err max | seed err max | stage times (s) |",
              "|" + "---|" * 15]
    for r in table:
        lines.append(
            f"| {r['scene']} | {r['mode']} | {r['resolution']} | {r['atoms']} | {r['steps']} | "
            f"{r['loop_s']:.1f} | {r['us_per_particle_step']:.3f} | "
            f"{100 * r['neigh_s'] / r['loop_s']:.1f} | {pct(r.get('err_ref_A'))} | "
            f"{pct(r.get('err_ref_D'))} | {pct(r.get('err_ref_P'))} | {pct(r.get('err_ref_R'))} | "
            f"{pct(r.get('err_ref_max'))} | {pct(r.get('err_seed_max'))} | "
            f"{r['stage_walltime_s']} |")
    lines += ["", "## Side by side (same matrix, same machine)", ""]
    by = {(r["scene"], r["mode"], r["resolution"]): r for r in table}

    def ratio(a, b, what):
        if a in by and b in by:
            ra, rb = by[a], by[b]
            errs = ", ".join(f"{m[0]} {pct(ra.get('err_ref_' + m[0]))} %" for m in METRICS)
            lines.append(f"- {what}: {rb['loop_s'] / ra['loop_s']:.1f}x faster "
                         f"({ra['loop_s']:.1f} s against {rb['loop_s']:.1f} s; run-time reduction "
                         f"{100 * (1 - ra['loop_s'] / rb['loop_s']):.1f} %); error of "
                         f"{' '.join(a)} against the reference: {errs}")

    for res in RESOLUTIONS:
        for unit in ("unit cell", f"unit cell ({COARSE_WALL[0]})"):
            ratio((unit, "fn", res), ("seven cells", "aps", res),
                  f"{unit} + FN against seven cells + APS ({res})")
            ratio((unit, "fn", res), ("seven cells", "verlet", res),
                  f"{unit} + FN against seven cells + Verlet ({res})")
    scenes = list(dict.fromkeys((r["scene"], r["resolution"]) for r in table))
    for scene, res in scenes:
        for fast, slow in (("fn", "aps"), ("verlet", "aps"), ("fn", "verlet"), ("fn", "cll")):
            a, b = by.get((scene, fast, res)), by.get((scene, slow, res))
            if a and b:
                lines.append(f"- {scene} ({res}): {fast} against {slow}: "
                             f"{b['loop_s'] / a['loop_s']:.2f}x")
    return "\n".join(lines) + "\n"


def plots(name, runs, results, table, reference, ref_label, out):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing (Debian: python3-matplotlib): no plots", file=sys.stderr)
        return
    colours = {"aps": "tab:red", "cll": "tab:orange", "verlet": "tab:blue", "fn": "tab:green"}
    markers = {"coarse": "s", "default": "o", "fine": "^"}
    if name != "scaling":
        fig, ax = plt.subplots(figsize=(7, 5))
        for r in table:
            if r.get("err_ref_max") is None or r["err_ref_max"] == 0.0:
                continue    # the reference and the other modes of its scene: no error
            face = colours[r["mode"]] if "unit" in r["scene"] else "none"
            ax.scatter(r["loop_s"], max(100 * r["err_ref_max"], 1e-3), marker=markers[r["resolution"]],
                       edgecolors=colours[r["mode"]], facecolors=face, s=50)
            ax.annotate(r["scene"].replace(" cells", "").replace("unit cell", "unit"),
                        (r["loop_s"], max(100 * r["err_ref_max"], 1e-3)), fontsize=6,
                        xytext=(3, 3), textcoords="offset points")
        for m, c in colours.items():
            ax.scatter([], [], color=c, label=m)
        for res, mk in markers.items():
            ax.scatter([], [], marker=mk, color="grey", label=res)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("LAMMPS loop time of the full drying schedule (s, 1 core)")
        ax.set_ylabel("largest stage error against the reference (%)")
        ax.set_title(f"Error against run time (filled: unit cells; open: real cells)\n"
                     f"reference: {ref_label} (its other neighbor modes give the same rows)",
                     fontsize=9)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "pareto.png"), dpi=120)
        plt.close(fig)
    # wall time per stage
    fig, ax = plt.subplots(figsize=(10, 5))
    for r in table:
        times = [float(t) for t in r["stage_walltime_s"].split()]
        style = "-" if "unit" in r["scene"] else "--"
        ax.plot(range(1, len(times) + 1), times, style, marker=markers[r["resolution"]],
                color=colours[r["mode"]], label=f"{r['scene']} {r['mode']} {r['resolution']}"
                + (f" np{r['ranks']}" if r["ranks"] > 1 else ""))
    ax.set_yscale("log")
    ax.set_xticks(range(1, 6))
    ax.set_xticklabels([f"{k}: x = {x}" for k, x in enumerate((1.0, 0.8, 0.6, 0.4, 0.2), 1)])
    ax.set_ylabel("wall time of the stage (s)")
    ax.set_title("Wall time per drying stage (solid: unit cells; dashed: real cells)")
    ax.legend(fontsize=6, ncol=1 if len(table) < 20 else 2, loc="upper left",
              bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(os.path.join(out, "stage_time.png"), dpi=120)
    plt.close(fig)
    if name == "scaling":
        return
    # the seed's Figure 5: seven cells and unit cell, ours (default resolution, FN for the unit
    # cell, Verlet for seven cells) beside the seed's Table 2
    picks = {}
    for r in runs:
        if r.res == "default" and r.rings == (1 if r.kind == "real" else 0) and not r.variant:
            if (r.kind == "real" and r.mode == "verlet") or (r.kind == "unit" and r.mode == "fn"):
                picks[r.kind] = results[r.label]["stages"]
    if not picks:
        return
    fig, axes = plt.subplots(2, 2, figsize=(8, 7))
    xs = sorted(SEED_SEVEN, reverse=True)
    for i, (ax, m) in enumerate(zip(axes.flat, METRICS)):
        ax.plot(xs, [SEED_SEVEN[x][i] for x in xs], "k-o", label="seed, seven cells (APS)")
        ax.plot(xs, [SEED_UNIT[x][i] for x in xs], "k--s", mfc="none", label="seed, unit cell (FN)")
        if "real" in picks:
            ax.plot([float(s["x"]) for s in picks["real"]], [float(s[m]) for s in picks["real"]],
                    "b-o", label="ours, seven cells (Verlet)")
        if "unit" in picks:
            ax.plot([float(s["x"]) for s in picks["unit"]], [float(s[m]) for s in picks["unit"]],
                    "g--s", mfc="none", label="ours, unit cell (FN)")
        if reference:
            ax.plot(xs, [reference[x][i] for x in xs if x in reference], "c:", label="ours, reference")
        ax.set_xlabel("X/X0")
        ax.set_ylabel(m)
        ax.invert_xaxis()
        ax.grid(alpha=0.3)
    axes.flat[0].legend(fontsize=7)
    fig.suptitle("Seed Figure 5: metrics against normalised moisture (D: ours equivalent, seed Feret)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "figure5.png"), dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    main()
