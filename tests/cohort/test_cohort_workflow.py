"""workflow/Snakefile run as a researcher runs it, on synthetic cohorts (make_cohort): locally
with Snakemake, then through a single-node Slurm cluster (slurm_cluster.py). Each test case is
one ctest test (tests/cohort/CMakeLists.txt); one whose tools are missing prints why and exits
with 77, which ctest counts as skipped."""
import csv
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import slurm_cluster  # noqa: E402

CLI = os.environ.get("PLASTICFIT_CLI", "")
MAKE_COHORT = os.environ.get("MAKE_COHORT", "")
SOURCE = os.environ.get("PLASTICFIT_SOURCE_DIR", "")
OUTPUT = os.environ.get("PLASTICFIT_TEST_OUTPUT", "/tmp/plasticfit-cohort-tests")
SNAKEFILE = os.path.join(SOURCE, "workflow", "Snakefile")
SLURM_PROFILE = os.path.join(SOURCE, "workflow", "profiles", "slurm")
SNAKEMAKE = shutil.which("snakemake")


def fresh_folder(test):
    folder = os.path.join(OUTPUT, test.id().split(".", 1)[1])
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(folder)
    return folder


def make_cohort(folder, subjects, spacing=3.0):
    subprocess.run([MAKE_COHORT, folder, str(subjects), str(spacing)], check=True,
                   capture_output=True)
    return os.path.join(folder, "manifest.csv")


def snakemake_command(manifest, out, *extra):
    return [SNAKEMAKE, "-s", SNAKEFILE, "--config", f"manifest={manifest}", f"out={out}",
            f"cli={CLI}", *extra]


def snakemake(folder, manifest, out, *extra, env=None):
    """Runs the workflow in `folder`; returns (exit code, its output), kept in run-N.log."""
    run = subprocess.run(snakemake_command(manifest, out, *extra), cwd=folder, env=env,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    number = len([f for f in os.listdir(folder) if f.startswith("run-")]) + 1
    with open(os.path.join(folder, f"run-{number}.log"), "w") as f:
        f.write(run.stdout)
    return run.returncode, run.stdout


def rerun_after_kill(folder, manifest, out, *extra):
    """Reruns a killed workflow as its user would: after --unlock when Snakemake says the
    folder is locked, and with --rerun-incomplete when it names files of jobs it could not
    record as done. Returns (exit code, log, what was needed)."""
    needed = []
    for _ in range(3):
        flags = ["--rerun-incomplete"] if "--rerun-incomplete" in needed else []
        code, log = snakemake(folder, manifest, out, *extra, *flags)
        if code != 0 and "--unlock" in log and "--unlock" not in needed:
            snakemake(folder, manifest, out, "--unlock")
            needed.append("--unlock")
        elif code != 0 and "IncompleteFilesException" in log and not flags:
            needed.append("--rerun-incomplete")
        else:
            break
    return code, log, needed


def jobs_of(log, rule):
    return len(re.findall(rf"^\s*(?:local)?rule {rule}:", log, flags=re.MULTILINE))


def read_summary(out):
    with open(os.path.join(out, "summary.csv"), newline="") as f:
        return {(r["subject"], r["organ"]): r for r in csv.DictReader(f)}


def read_obj_vertices(path):
    with open(path) as f:
        return [tuple(map(float, line.split()[1:4])) for line in f if line.startswith("v ")]


def reports(out):
    """The modification times of the fits' report.json files, by (subject, organ folder)."""
    found = {}
    for subject in sorted(os.listdir(out)) if os.path.isdir(out) else []:
        folder = os.path.join(out, subject)
        if not os.path.isdir(folder) or subject.startswith("."):
            continue
        for organ in sorted(os.listdir(folder)):
            if organ == "separated":
                continue
            report = os.path.join(folder, organ, "report.json")
            if os.path.exists(report):
                found[(subject, organ)] = os.stat(report).st_mtime_ns
    return found


def long_box_stretch(subject_number):
    return 1.2 + 0.005 * subject_number  # as make_cohort.cpp makes it


class Needs:
    @staticmethod
    def snakemake():
        if not SNAKEMAKE:
            raise unittest.SkipTest("snakemake is not installed (packaging/debian-packages.txt)")


class CohortWorkflow(unittest.TestCase):
    def setUp(self):
        Needs.snakemake()
        self.folder = fresh_folder(self)

    def test_runs_locally_and_reruns_only_what_failed(self):
        manifest = make_cohort(self.folder, 2)
        out = os.path.join(self.folder, "out")
        template = os.path.join(self.folder, "subjects", "s001", "short", "template.obj")
        with open(template) as f:
            good = f.read()
        lines = good.splitlines(keepends=True)
        last_face = max(i for i, line in enumerate(lines) if line.startswith("f "))
        with open(template, "w") as f:
            f.write("".join(lines[:last_face] + lines[last_face + 1:]))  # a hole

        code, log = snakemake(self.folder, manifest, out, "--cores", "2", "--keep-going")
        self.assertNotEqual(code, 0, "a fit failed")
        self.assertEqual(jobs_of(log, "fit"), 4, log)
        summary = read_summary(out)
        self.assertEqual(len(summary), 4)
        failed = summary[("s001", "short")]
        self.assertEqual(failed["status"], "failed")
        self.assertIn(template, failed["reason"])
        self.assertEqual(failed["separation"], "not run")
        self.assertFalse(os.path.exists(os.path.join(out, "s001", "short", "report.json")))
        self.assertEqual(summary[("s001", "long")]["status"], "finished")
        for organ in ("long box", "short box"):
            row = summary[("s002", organ)]
            self.assertEqual(row["status"], "finished", row)
            self.assertLess(float(row["icp_max_mm"]), 0.1, row)
            self.assertEqual(row["separation"], "separated", row)
        # The fit's known answer: the long box stretched along x.
        rest = read_obj_vertices(os.path.join(self.folder, "subjects", "s002", "long_box.obj"))
        result = read_obj_vertices(os.path.join(out, "s002", "long_box", "result.obj"))
        stretch = long_box_stretch(2)
        error = max(abs(r[0] - stretch * p[0]) + abs(r[1] - p[1]) + abs(r[2] - p[2])
                    for p, r in zip(rest, result))
        self.assertLess(error, 0.5)
        for name in ("long_box.obj", "long_box.vtu", "short_box.obj", "short_box.vtu"):
            self.assertTrue(os.path.exists(os.path.join(out, "s002", "separated", name)), name)
        with open(os.path.join(out, "s002", "long_box", "estimate.json")) as f:
            estimate = json.load(f)
        with open(os.path.join(out, "s002", "long_box", "report.json")) as f:
            self.assertEqual(estimate["tets"], json.load(f)["mesh"]["tets"])

        finished = reports(out)
        code, log = snakemake(self.folder, manifest, out, "--cores", "2", "--keep-going")
        self.assertNotEqual(code, 0)
        self.assertEqual(jobs_of(log, "fit"), 1, "only the failed fit is retried\n" + log)
        self.assertEqual(reports(out), finished)

        with open(template, "w") as f:
            f.write(good)
        code, log = snakemake(self.folder, manifest, out, "--cores", "2", "--keep-going")
        self.assertEqual(code, 0, log)
        self.assertEqual(jobs_of(log, "fit"), 1, log)
        self.assertEqual(jobs_of(log, "separate"), 1, log)
        now = reports(out)
        self.assertEqual({k: v for k, v in now.items() if k in finished}, finished)
        self.assertEqual(read_summary(out)[("s001", "short")]["status"], "finished")
        self.assertEqual(read_summary(out)[("s001", "short")]["separation"], "separated")

        code, log = snakemake(self.folder, manifest, out, "--cores", "2")
        self.assertEqual(code, 0, log)
        self.assertIn("Nothing to be done", log)

    def test_a_killed_run_finishes_only_the_rest(self):
        manifest = make_cohort(self.folder, 6, 2.0)
        out = os.path.join(self.folder, "out")
        with open(os.path.join(self.folder, "killed.log"), "w") as log:
            run = subprocess.Popen(snakemake_command(manifest, out, "--cores", "1"),
                                   cwd=self.folder, stdout=log, stderr=subprocess.STDOUT,
                                   start_new_session=True)
            deadline = time.monotonic() + 300
            while len(reports(out)) < 3 and run.poll() is None and time.monotonic() < deadline:
                time.sleep(0.05)
            # Snakemake, its job's shell and the fit at once, as a closed terminal or a dead
            # node would end them.
            os.killpg(run.pid, signal.SIGKILL)
            run.wait()
        before = reports(out)
        self.assertGreaterEqual(len(before), 3)
        self.assertLess(len(before), 12, "killed halfway")

        code, log, needed = rerun_after_kill(self.folder, manifest, out, "--cores", "2")
        self.assertEqual(code, 0, log)
        print(f"rerun after {', '.join(needed) or 'nothing else'}")
        after = reports(out)
        self.assertEqual(len(after), 12)
        kept = [k for k, v in before.items() if after[k] == v]
        # The fit whose report was written as the kill came is marked incomplete and redone.
        self.assertGreaterEqual(len(kept), len(before) - 1)
        self.assertEqual(jobs_of(log, "fit"), 12 - len(kept), log)
        self.assertTrue(all(r["status"] == "finished" for r in read_summary(out).values()))

    def test_a_broken_manifest_names_its_line(self):
        manifest = make_cohort(self.folder, 1)
        with open(manifest, "a") as f:
            f.write("s002,subjects/nowhere\n")
        out = os.path.join(self.folder, "out")
        code, log = snakemake(self.folder, manifest, out, "--cores", "1")
        self.assertNotEqual(code, 0)
        missing = os.path.join(self.folder, "subjects", "nowhere")
        self.assertIn(f"{manifest}:4: no such case or project: {missing}", log)

        with open(manifest, "w") as f:
            f.write("patient,case\ns001,subjects/s001/long\n")
        code, log = snakemake(self.folder, manifest, out, "--cores", "1")
        self.assertNotEqual(code, 0)
        self.assertIn(f"{manifest}:1: the header must be 'subject,case' or 'subject,case,organ'",
                      log)
        self.assertFalse(os.path.exists(os.path.join(out, "s001")))


def fit_processes(out):
    """Process ids of plasticfit-cli fits writing under `out`."""
    found = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as f:
                args = f.read().split(b"\0")
        except OSError:
            continue
        if args and args[0].endswith(b"plasticfit-cli") and b"fit" in args and \
                any(a.startswith(out.encode()) for a in args):
            found.append(int(pid))
    return found


def job_times(cluster, job_ids):
    lines = []
    for job in job_ids:
        run = subprocess.run(["scontrol", "show", "job", "--oneliner", job], env=cluster.env(),
                             capture_output=True, text=True)
        fields = dict(item.split("=", 1) for item in run.stdout.split() if "=" in item)
        lines.append(f"  job {job}: {fields.get('JobName')} {fields.get('JobState')} "
                     f"{fields.get('StartTime')} .. {fields.get('EndTime')} "
                     f"({fields.get('RunTime')}), asked for {fields.get('MinMemoryNode', '')}")
    return lines


class SlurmWorkflow(unittest.TestCase):
    def setUp(self):
        Needs.snakemake()
        absent = slurm_cluster.missing()
        if absent:
            raise unittest.SkipTest(f"{', '.join(absent)} not installed: the single-node Slurm "
                                    "needs slurm-wlm and munge (.ci/cluster-packages.txt)")
        self.folder = fresh_folder(self)
        # Short, for munge's socket: the test's own folder may be too deep.
        cluster_folder = tempfile.mkdtemp(prefix="pf-slurm-")
        self.addCleanup(shutil.rmtree, cluster_folder, ignore_errors=True)
        self.cluster = slurm_cluster.SlurmCluster(cluster_folder)
        self.addCleanup(self.cluster.stop)
        self.cluster.start()

    def test_runs_on_a_single_node_cluster(self):
        manifest = make_cohort(self.folder, 2, 1.5)
        local = os.path.join(self.folder, "local")
        code, log = snakemake(self.folder, manifest, local, "--cores", "2")
        self.assertEqual(code, 0, log)

        out = os.path.join(self.folder, "slurm")
        started = time.monotonic()
        with open(os.path.join(self.folder, "slurm-first.log"), "w") as log_file:
            run = subprocess.Popen(
                snakemake_command(manifest, out, "--profile", SLURM_PROFILE),
                cwd=self.folder, env=self.cluster.env(), stdout=log_file,
                stderr=subprocess.STDOUT, start_new_session=True)
            killed = None
            deadline = time.monotonic() + 300
            while killed is None and run.poll() is None and time.monotonic() < deadline:
                fits = fit_processes(out)
                if fits:
                    killed = fits[0]
                    with open(f"/proc/{killed}/cmdline", "rb") as f:
                        killed_args = f.read().split(b"\0")
                    os.kill(killed, signal.SIGKILL)  # a task that crashed on its node
                time.sleep(0.02)
            code = run.wait(timeout=600)
        first_seconds = time.monotonic() - started
        with open(os.path.join(self.folder, "slurm-first.log")) as f:
            first = f.read()
        self.assertIsNotNone(killed, first)
        self.assertNotEqual(code, 0, "the killed task failed\n" + first)
        killed_folder = next(a.decode() for a in killed_args if a.decode().startswith(out))
        summary = read_summary(out)
        not_finished = [k for k, r in summary.items() if r["status"] != "finished"]
        self.assertEqual(len(not_finished), 1, summary)
        self.assertFalse(os.path.exists(os.path.join(killed_folder, "report.json")))

        started = time.monotonic()
        code, second = snakemake(self.folder, manifest, out, "--profile", SLURM_PROFILE,
                                 env=self.cluster.env())
        second_seconds = time.monotonic() - started
        self.assertEqual(code, 0, second)
        self.assertEqual(jobs_of(second, "fit"), 1, "the killed task reruns alone\n" + second)
        self.assertEqual(len(reports(out)), 4)

        # The same fits as the local run, to 1e-9 of each organ's size.
        for subject in ("s001", "s002"):
            for folder in sorted(os.listdir(os.path.join(local, subject))):
                for name in sorted(os.listdir(os.path.join(local, subject, folder))):
                    if not name.endswith(".obj"):
                        continue
                    a = read_obj_vertices(os.path.join(local, subject, folder, name))
                    b = read_obj_vertices(os.path.join(out, subject, folder, name))
                    self.assertEqual(len(a), len(b), name)
                    size = max(max(p[i] for p in a) - min(p[i] for p in a) for i in range(3))
                    difference = max(abs(p[i] - q[i]) for p, q in zip(a, b) for i in range(3))
                    self.assertLessEqual(difference, 1e-9 * size, f"{subject}/{folder}/{name}")

        ids = re.findall(r"external jobid '(\d+)'", first + second)
        print(f"Slurm jobs (first run {first_seconds:.1f} s with the fit killed, rerun "
              f"{second_seconds:.1f} s):")
        print("\n".join(job_times(self.cluster, ids)))


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: test_cohort_workflow.py Class.test_name")
    result = unittest.TextTestRunner(verbosity=2).run(
        unittest.defaultTestLoader.loadTestsFromName(sys.argv[1], sys.modules[__name__]))
    if result.skipped and result.wasSuccessful() and not result.testsRun - len(result.skipped):
        print(f"skipped: {result.skipped[0][1]}")
        sys.exit(77)
    sys.exit(0 if result.wasSuccessful() else 1)


if __name__ == "__main__":
    main()
