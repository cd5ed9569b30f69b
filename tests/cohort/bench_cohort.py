#!/usr/bin/env python3
"""Benchmark (not a test): the cohort workflow's goals on a synthetic cohort of SUBJECTS x 2
organs (make_cohort). Locally: a full run, a rerun that must do nothing, then a fresh run killed
(SIGKILL to Snakemake and its jobs) once half the fits are done and rerun, which must finish
only the rest. With --slurm, the same cohort through a single-node Slurm started in a temporary
folder, its results compared with the local run's to 1e-9 of each organ's size. Prints the
figures; exits 1 when a goal is missed. Run from the repository after building:
  tests/cohort/bench_cohort.py [subjects=50] [--slurm]"""
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
source = os.path.dirname(os.path.dirname(here))
os.environ.setdefault("PLASTICFIT_SOURCE_DIR", source)
os.environ.setdefault("PLASTICFIT_CLI", os.path.join(source, "build/release/app/cli/plasticfit-cli"))
os.environ.setdefault("MAKE_COHORT", os.path.join(source, "build/release/tests/cohort/make_cohort"))
sys.path.insert(0, here)
import slurm_cluster  # noqa: E402
import test_cohort_workflow as runs  # noqa: E402


def check(condition, text):
    print(("ok:     " if condition else "MISSED: ") + text)
    return condition


def compare(a_out, b_out):
    """Largest difference of the two runs' result vertices over the organ's size."""
    worst = 0.0
    count = 0
    for subject in sorted(os.listdir(a_out)):
        folder = os.path.join(a_out, subject)
        if subject.startswith(".") or not os.path.isdir(folder):
            continue
        for organ in sorted(os.listdir(folder)):
            for name in sorted(os.listdir(os.path.join(folder, organ))):
                if name.endswith(".obj"):
                    a = runs.read_obj_vertices(os.path.join(folder, organ, name))
                    b = runs.read_obj_vertices(os.path.join(b_out, subject, organ, name))
                    size = max(max(p[i] for p in a) - min(p[i] for p in a) for i in range(3))
                    d = max(abs(p[i] - q[i]) for p, q in zip(a, b) for i in range(3))
                    worst = max(worst, d / size)
                    count += 1
    return worst, count


def main():
    subjects = int(next((a for a in sys.argv[1:] if a.isdigit()), "50"))
    folder = tempfile.mkdtemp(prefix="bench_cohort-")
    manifest = runs.make_cohort(folder, subjects)
    tasks = 2 * subjects
    good = True

    out = os.path.join(folder, "local")
    start = time.monotonic()
    code, log = runs.snakemake(folder, manifest, out, "--cores", "2", "--keep-going")
    seconds = time.monotonic() - start
    done = runs.reports(out)
    good &= check(code == 0 and len(done) == tasks,
                  f"local run: {len(done)} of {tasks} fits, {runs.jobs_of(log, 'separate')} "
                  f"separations in {seconds:.1f} s (exit {code})")
    missing = [p for s in range(1, subjects + 1) for p in (
        os.path.join(out, f"s{s:03d}", "separated", "report.json"),)
        if not os.path.exists(p)]
    good &= check(not missing and os.path.exists(os.path.join(out, "summary.csv")),
                  f"every separation and the summary present ({len(missing)} missing)")
    start = time.monotonic()
    code, log = runs.snakemake(folder, manifest, out, "--cores", "2")
    good &= check(code == 0 and "Nothing to be done" in log and runs.reports(out) == done,
                  f"rerun does nothing ({time.monotonic() - start:.1f} s)")

    killed = os.path.join(folder, "killed")
    with open(os.path.join(folder, "killed.log"), "w") as log_file:
        run = subprocess.Popen(runs.snakemake_command(manifest, killed, "--cores", "2"),
                               cwd=folder, stdout=log_file, stderr=subprocess.STDOUT,
                               start_new_session=True)
        while len(runs.reports(killed)) < tasks // 2 and run.poll() is None:
            time.sleep(0.05)
        os.killpg(run.pid, signal.SIGKILL)
        run.wait()
    before = runs.reports(killed)
    code, log, needed = runs.rerun_after_kill(folder, manifest, killed, "--cores", "2",
                                              "--keep-going")
    after = runs.reports(killed)
    kept = sum(1 for k, v in before.items() if after.get(k) == v)
    good &= check(code == 0 and len(after) == tasks and runs.jobs_of(log, "fit") == tasks - kept,
                  f"killed with {len(before)} of {tasks} fits done; rerun "
                  f"({' '.join(needed + [''])}exit {code}) ran "
                  f"{runs.jobs_of(log, 'fit')} fits, kept {kept}")

    if "--slurm" in sys.argv:
        absent = slurm_cluster.missing()
        if absent:
            print(f"skipped Slurm: {', '.join(absent)} not installed")
        else:
            cluster = slurm_cluster.SlurmCluster(tempfile.mkdtemp(prefix="pf-slurm-"))
            try:
                cluster.start()
                slurm = os.path.join(folder, "slurm")
                start = time.monotonic()
                code, log = runs.snakemake(folder, manifest, slurm, "--profile",
                                           runs.SLURM_PROFILE, env=cluster.env())
                seconds = time.monotonic() - start
                ids = [int(i) for i in __import__("re").findall(r"external jobid '(\d+)'", log)]
                good &= check(code == 0 and len(runs.reports(slurm)) == tasks,
                              f"Slurm run: {len(ids)} jobs (ids {min(ids, default=0)}-"
                              f"{max(ids, default=0)}) in {seconds:.1f} s (exit {code})")
                worst, count = compare(out, slurm)
                good &= check(worst <= 1e-9, f"Slurm results equal the local run's: largest "
                                             f"difference {worst:.3g} of the organ's size over "
                                             f"{count} meshes")
            finally:
                cluster.stop()
                shutil.rmtree(cluster.folder, ignore_errors=True)
    shutil.rmtree(folder, ignore_errors=True)
    sys.exit(0 if good else 1)


if __name__ == "__main__":
    main()
