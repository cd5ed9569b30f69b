"""A single-node Slurm cluster in a temporary folder, for tests: munged with its key and socket
there, slurmctld and one slurmd on localhost on free ports, the node's CPUs and RealMemory as
`slurmd -C` reports them, proctrack/linuxproc and task/none (no cgroups), no accounting.
Clients find it through SLURM_CONF, which env() sets. The folder's path must be short: munge's
socket lives there, and a Unix socket's path has at most 107 characters. Needs slurm-wlm and munge; missing() says
which program is absent. Started as the user it runs as (root in CI, which Slurm allows)."""
import getpass
import os
import re
import shutil
import socket
import subprocess
import time

PROGRAMS = ("munged", "slurmctld", "slurmd", "sbatch", "scontrol", "scancel")


def missing():
    """The programs a cluster needs that are not installed, or []."""
    return [p for p in PROGRAMS if not shutil.which(p) and not os.path.exists(f"/usr/sbin/{p}")]


def _program(name):
    return shutil.which(name) or f"/usr/sbin/{name}"


def _free_ports(count):
    sockets = [socket.socket() for _ in range(count)]
    for s in sockets:
        s.bind(("127.0.0.1", 0))
    ports = [s.getsockname()[1] for s in sockets]
    for s in sockets:
        s.close()
    return ports


class SlurmCluster:
    def __init__(self, folder):
        self.folder = os.path.abspath(folder)
        self.conf = os.path.join(self.folder, "slurm.conf")
        self.socket = os.path.join(self.folder, "munge", "munge.socket")
        self.node = socket.gethostname().split(".")[0]
        self._started = []

    def env(self, base=None):
        env = dict(os.environ if base is None else base)
        env["SLURM_CONF"] = self.conf
        return env

    def _run(self, *args):
        run = subprocess.run(args, env=self.env(), capture_output=True, text=True)
        if run.returncode != 0:
            raise RuntimeError(f"{args[0]} failed: {run.stderr.strip() or run.stdout.strip()}")

    def start(self):
        munge = os.path.join(self.folder, "munge")
        for sub in ("munge", "state", "spool", "log"):
            os.makedirs(os.path.join(self.folder, sub), exist_ok=True)
        key = os.path.join(munge, "munge.key")
        with open(key, "wb") as f:
            f.write(os.urandom(1024))
        os.chmod(key, 0o600)
        self._run(_program("munged"), "--force", f"--socket={self.socket}", f"--key-file={key}",
                  f"--pid-file={munge}/munged.pid", f"--log-file={munge}/munged.log",
                  f"--seed-file={munge}/munged.seed")
        self._started.append("munged")
        node = subprocess.run([_program("slurmd"), "-C"], capture_output=True, text=True,
                              check=True).stdout.splitlines()[0]
        cpus = re.search(r"CPUs=(\d+)", node).group(1)
        memory = re.search(r"RealMemory=(\d+)", node).group(1)
        controller_port, node_port = _free_ports(2)
        user = getpass.getuser()
        with open(self.conf, "w") as f:
            f.write(f"""ClusterName=plasticfit-test
SlurmctldHost={self.node}(127.0.0.1)
SlurmctldPort={controller_port}
SlurmdPort={node_port}
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={self.socket}
SlurmUser={user}
SlurmdUser={user}
StateSaveLocation={self.folder}/state
SlurmdSpoolDir={self.folder}/spool
SlurmctldPidFile={self.folder}/slurmctld.pid
SlurmdPidFile={self.folder}/slurmd.pid
SlurmctldLogFile={self.folder}/log/slurmctld.log
SlurmdLogFile={self.folder}/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
MinJobAge=3600
SchedulerParameters=sched_interval=2
NodeName={self.node} NodeAddr=127.0.0.1 CPUs={cpus} RealMemory={memory} State=UNKNOWN
PartitionName=test Nodes={self.node} Default=YES MaxTime=INFINITE State=UP
""")
        self._run(_program("slurmctld"), "-i")
        self._started.append("slurmctld")
        self._run(_program("slurmd"))
        self._started.append("slurmd")
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            run = subprocess.run(["sinfo", "--noheader", "--format=%t"], env=self.env(),
                                 capture_output=True, text=True)
            if run.returncode == 0 and run.stdout.strip() in ("idle", "mix", "alloc"):
                return
            time.sleep(0.5)
        raise RuntimeError(f"the node did not come up: see {self.folder}/log")

    def stop(self):
        """Ends the daemons this cluster started, by their pid files, and waits for them."""
        if "slurmctld" in self._started:
            # Stops slurmctld and the slurmd it knows.
            subprocess.run(["scontrol", "shutdown"], env=self.env(), capture_output=True)
        for name in ("slurmd", "slurmctld"):
            self._wait_for_exit(os.path.join(self.folder, f"{name}.pid"))
        if "munged" in self._started:
            subprocess.run([_program("munged"), "--stop", f"--socket={self.socket}"],
                           capture_output=True)
        self._started = []

    @staticmethod
    def _wait_for_exit(pid_file, seconds=30):
        try:
            with open(pid_file) as f:
                pid = int(f.read().strip())
        except (OSError, ValueError):
            return
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            try:
                os.kill(pid, 0)
            except ProcessLookupError:
                return
            time.sleep(0.2)
        os.kill(pid, 15)
