#!/usr/bin/python3
"""Kill a checkpointed drying job with SIGKILL mid-stage, resume it, and compare its stage rows.

  check_resume.py --lmp LMP --out DIR [--np N] [--example in.drying_sevencell] [--every STEPS]
                  [--var NAME VALUE ...]

Three jobs of one drying example (shortened stages, so that the test is quick), each in its own
folder under DIR, all through tools/resume_drying.sh (restart files every STEPS steps and at every
stage end, examples/common/in.drying_run):
  straight  runs to the end of the schedule;
  killed    is killed with SIGKILL (every process of the job, the MPI ranks included) while the
            third stage runs (after a checkpoint inside that stage), then the same command
            resumes it from the last complete checkpoint;
  single    the example without checkpoints (one run), for information only: its rows differ by
            the round-off of the neighbor-list rebuilds and atom sorts at the run ends.
Asserted: the killed job had finished fewer stages than the schedule when it was killed, the
wrapper refuses to resume while another process holds the job's log open (a rank still running), its
resumed run started from a checkpoint after step 0, and its stage rows equal the straight job's
to 1e-6 of each column's scale (every column but walltime). Exit 0 ok, 1 failed, 77 no lmp.
"""
import argparse
import os
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from drying_examples import REPO, compare_tables, example_folder, read_table, stem  # noqa: E402

WRAPPER = os.path.join(REPO, "tools", "resume_drying.sh")


def manifest_entries(path):
    """(step, file, stages to go) of every checkpoint written so far."""
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [(int(float(w[0])), w[1], int(float(w[2])))
                for w in (line.split() for line in f if line.strip() and not line.startswith("#"))]


def session_processes(sid):
    """pids of the processes (not zombies) in session sid."""
    found = []
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                with open(f"/proc/{d}/stat") as f:
                    fields = f.read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[3]) == sid and fields[0] != "Z":
                found.append(int(d))
    return found


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--lmp", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--np", type=int, default=1)
    ap.add_argument("--example", default="in.drying_sevencell")
    ap.add_argument("--every", type=int, default=300, help="checkpoint interval (steps)")
    ap.add_argument("--var", nargs=2, action="append", default=None, metavar=("NAME", "VALUE"))
    args = ap.parse_args()
    lmp = os.path.abspath(args.lmp)
    if not os.path.exists(lmp):
        print(f"{lmp} does not exist: skipped")
        return 77
    # short stages (8 us, about 730 steps of the seven cells), a dump frame per stage at most
    variables = args.var if args.var is not None else [("stage_time", "8.0"), ("dump_every", "8.0")]
    lmp_vars = [w for name, value in variables for w in ("-var", name, value)]
    env = dict(os.environ, LMP=lmp)
    if args.np > 1:
        env["MPIRUN"] = f"mpirun --allow-run-as-root --oversubscribe -np {args.np}"
    else:
        env.pop("MPIRUN", None)
    name = stem(args.example)
    os.makedirs(args.out, exist_ok=True)

    def folder(job):
        return example_folder(args.example, os.path.join(args.out, job))

    def wrapper(cwd, src, wait=True):
        cmd = [WRAPPER, src, str(args.every), "-screen", "none"] + lmp_vars
        if wait:
            subprocess.run(cmd, cwd=cwd, env=env, check=True, stdout=subprocess.DEVNULL)
            return None
        return subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.DEVNULL, start_new_session=True)

    t0 = time.time()
    src, straight = folder("straight")
    wrapper(straight, src)
    print(f"straight job: {time.time() - t0:.1f} s, "
          f"{len(manifest_entries(os.path.join(straight, name + '.checkpoints')))} checkpoints")

    src, killed = folder("killed")
    manifest = os.path.join(killed, name + ".checkpoints")
    job = wrapper(killed, src, wait=False)
    stages = len(read_table(os.path.join(straight, name + ".csv"))[1])
    deadline = time.time() + 1800
    # wait for a checkpoint inside stage 3 (two stages done, the last entry not at a stage end)
    while True:
        entries = manifest_entries(manifest)
        inside = [e for e in entries if e[2] == stages - 2]
        if len(inside) >= 2 or job.poll() is not None or time.time() > deadline:
            break
        time.sleep(0.05)
    if job.poll() is not None:
        print(f"the job ended (code {job.returncode}) before a checkpoint inside stage 3: cannot test")
        return 1
    time.sleep(0.2)    # into the next run, between checkpoints
    # the whole job: Open MPI puts every rank in a process group of its own, so a SIGKILL to the
    # wrapper's group alone leaves the ranks going on with the schedule (measured), concurrently
    # with the resumed job
    while pids := session_processes(job.pid):
        for pid in pids:
            try:
                os.kill(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
        time.sleep(0.05)
    job.wait()
    entries = manifest_entries(manifest)
    done = len(read_table(os.path.join(killed, name + ".csv"))[1]) if os.path.exists(
        os.path.join(killed, name + ".csv")) else 0
    last = entries[-1]
    print(f"killed at about step {last[0]}+: {done} of {stages} stages in its CSV, last checkpoint "
          f"{last[1]} at step {last[0]} ({last[2]} stage(s) to go)")
    ok = done < stages and last[0] > 0 and last[2] > 0
    # the wrapper refuses to resume while a process of the old job still writes its log
    with open(os.path.join(killed, f"log.{name}"), "a") as log:
        holder = subprocess.Popen(["sleep", "60"], stdout=log)
    refused = subprocess.run([WRAPPER, src, str(args.every)], cwd=killed, env=env, capture_output=True,
                             text=True)
    holder.kill()
    holder.wait()
    print(f"resume while log.{name} is open elsewhere: exit {refused.returncode}, {refused.stderr.strip()}")
    ok &= refused.returncode == 1 and f"process {holder.pid} still writes" in refused.stderr
    t1 = time.time()
    wrapper(killed, src)
    resumed_logs = [f for f in os.listdir(killed) if f.startswith(f"log.{name}.resumed.")]
    print(f"resumed in {time.time() - t1:.1f} s ({', '.join(resumed_logs)})")
    ok &= resumed_logs == [f"log.{name}.resumed.{last[0]}"]
    ok &= compare_tables(os.path.join(killed, name + ".csv"), os.path.join(straight, name + ".csv"),
                         1e-6, label="killed and resumed against straight: ")[0]

    src, single = folder("single")
    mpirun = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(args.np)] if args.np > 1 else []
    subprocess.run(mpirun + [lmp, "-in", src, "-log", "log.lammps", "-screen", "none"] + lmp_vars,
                   cwd=single, check=True)
    compare_tables(os.path.join(single, name + ".csv"), os.path.join(straight, name + ".csv"), 1.0,
                   label="(information) one run without checkpoints against straight: ")
    print("resume: ok" if ok else "resume: FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
