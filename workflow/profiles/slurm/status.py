#!/usr/bin/env python3
"""Snakemake's --cluster-status for Slurm: prints running, success or failed for a job id.

Asks scontrol (the controller keeps a finished job for MinJobAge, 300 s by default), then
sacct (when the cluster keeps accounts). A job that neither knows has left no record of how it
ended, so it is taken as failed: Snakemake reruns it rather than trust outputs it cannot check.
A controller that does not answer is asked again at the next poll.
"""
import subprocess
import sys

RUNNING = {"PENDING", "CONFIGURING", "RUNNING", "COMPLETING", "SUSPENDED", "REQUEUED",
           "REQUEUE_HOLD", "REQUEUE_FED", "RESIZING", "SIGNALING", "STAGE_OUT", "RESV_DEL_HOLD"}


def answer(state):
    if state == "COMPLETED":
        return "success"
    return "running" if state in RUNNING else "failed"


def scontrol_state(job):
    run = subprocess.run(["scontrol", "show", "job", "--oneliner", job],
                         capture_output=True, text=True)
    if run.returncode != 0:
        if "Invalid job id" in run.stderr:
            return None
        raise RuntimeError(run.stderr.strip())
    for item in run.stdout.split():
        if item.startswith("JobState="):
            return item.split("=", 1)[1]
    return None


def sacct_state(job):
    run = subprocess.run(["sacct", "--jobs", job, "--noheader", "--parsable2", "--allocations",
                          "--format=State"], capture_output=True, text=True)
    states = run.stdout.split()
    # "CANCELLED by 0" is one state in two words.
    return states[0] if run.returncode == 0 and states else None


def main():
    job = sys.argv[1].split(";")[0]
    try:
        state = scontrol_state(job) or sacct_state(job)
    except (OSError, RuntimeError) as e:
        print(f"status.py: job {job}: {e}; asking again later", file=sys.stderr)
        print("running")
        return
    if state is None:
        print(f"status.py: job {job} is unknown to scontrol and sacct: taken as failed",
              file=sys.stderr)
        print("failed")
        return
    print(answer(state))


if __name__ == "__main__":
    main()
