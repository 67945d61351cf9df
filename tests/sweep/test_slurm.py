#!/usr/bin/python3
"""`opspace sweep slurm` on a one-node Slurm started by this test (docs/sweeps.md).

munged (as the munge user), slurmctld and slurmd on 127.0.0.1, on ports free at test time,
everything in a temporary folder, stopped by their PIDs at the end. A 60-run sweep in 8 shards is
submitted held; all shards but one are released; that one is cancelled; `missing` must name
exactly it; resubmitting completes the sweep; the merged summary equals the local backend's.
Skipped (the message "SKIPPED: slurm ...") when slurm-wlm or munge is not installed.
"""
import os
import pwd
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import unittest

EXE = os.environ.get("OPSPACE_EXE", "")
HERE = os.environ.get("SWEEPTEST_DIR", os.path.dirname(os.path.abspath(__file__)))
TOOLS = ["munged", "slurmctld", "slurmd", "sbatch", "squeue", "scontrol", "scancel", "sinfo"]

CONF = """ClusterName=opspacetest
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={tmp}/munge/munge.socket
SlurmctldPort={ctld_port}
SlurmdPort={slurmd_port}
StateSaveLocation={tmp}/state
SlurmdSpoolDir={tmp}/spool
SlurmctldPidFile={tmp}/slurmctld.pid
SlurmdPidFile={tmp}/slurmd.pid
SlurmctldLogFile={tmp}/slurmctld.log
SlurmdLogFile={tmp}/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmdParameters=config_overrides
ReturnToService=2
MpiDefault=none
SchedulerParameters=default_queue_depth=1000,sched_min_interval=0,batch_sched_delay=0,bf_interval=1
NodeName=localhost NodeAddr=127.0.0.1 CPUs={cpus} RealMemory=1000 State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
"""


def free_ports(n):
    socks = [socket.socket() for _ in range(n)]
    for s in socks:
        s.bind(("127.0.0.1", 0))
    ports = [s.getsockname()[1] for s in socks]
    for s in socks:
        s.close()
    return ports


def wait_for(what, cond, timeout=90):
    t0 = time.time()
    while time.time() - t0 < timeout:
        if cond():
            return
        time.sleep(0.3)
    raise AssertionError(f"timed out waiting for {what}")


class SlurmSweep(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        missing = [t for t in TOOLS if not shutil.which(t)]
        if missing or os.geteuid() != 0:
            print(f"SKIPPED: slurm: {'missing ' + ' '.join(missing) if missing else 'not root'} "
                  "(scripts/deps installs slurm-wlm and munge)")
            raise unittest.SkipTest("slurm not available")
        cls.tmp = tempfile.mkdtemp(prefix="opspace_slurmtest_")
        os.chmod(cls.tmp, 0o755)
        cls.procs = []
        try:
            cls.start()
        except Exception:
            cls.stop()
            raise

    @classmethod
    def start(cls):
        t = cls.tmp
        munge = pwd.getpwnam("munge")
        os.makedirs(f"{t}/munge")
        os.chmod(f"{t}/munge", 0o755)  # munged: "execute permissions for all required"
        os.chown(f"{t}/munge", munge.pw_uid, munge.pw_gid)
        for d in ("state", "spool"):
            os.makedirs(f"{t}/{d}")
        ctld, slurmd = free_ports(2)
        with open(f"{t}/slurm.conf", "w") as f:
            f.write(CONF.format(tmp=t, ctld_port=ctld, slurmd_port=slurmd, cpus=os.cpu_count()))
        cls.env = dict(os.environ, SLURM_CONF=f"{t}/slurm.conf")
        # munged first (slurmd waited 156 s for it otherwise), as the munge user: it refuses root.
        cls.spawn(["munged", "-F", f"--socket={t}/munge/munge.socket",
                   f"--pid-file={t}/munge/munged.pid", f"--log-file={t}/munge/munged.log",
                   f"--seed-file={t}/munge/munged.seed"], user=munge.pw_uid, group=munge.pw_gid)
        wait_for("munged", lambda: os.path.exists(f"{t}/munge/munge.socket"), 30)
        cls.spawn(["slurmctld", "-D", "-f", f"{t}/slurm.conf"])
        cls.spawn(["slurmd", "-D", "-N", "localhost", "-f", f"{t}/slurm.conf"])
        wait_for("the node to be idle", lambda: cls.slurm("sinfo", "-h", "-N", "-o", "%t").strip()
                 == "idle")

    @classmethod
    def spawn(cls, args, **kw):
        log = open(os.path.join(cls.tmp, os.path.basename(args[0]) + ".out"), "w")
        cls.procs.append(subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT,
                                          env=getattr(cls, "env", None), **kw))

    @classmethod
    def stop(cls):
        for p in reversed(cls.procs):  # slurmd, slurmctld, munged: by their PIDs
            p.terminate()
            try:
                p.wait(timeout=15)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        shutil.rmtree(cls.tmp, ignore_errors=True)

    @classmethod
    def tearDownClass(cls):
        cls.stop()

    @classmethod
    def slurm(cls, *args):
        return subprocess.run(list(args), capture_output=True, text=True, env=cls.env,
                              timeout=60).stdout

    def sweep(self, *args):
        p = subprocess.run([EXE, "sweep", *args], capture_output=True, text=True, env=self.env,
                           timeout=200)
        self.assertEqual(p.returncode, 0, f"sweep {args}:\n{p.stdout}\n{p.stderr}")
        return p.stdout

    def ids(self, out):
        jobs = dict(line.split()[:2] for line in out.splitlines()
                    if line.startswith(("array ", "merge ")))
        return jobs.get("array"), jobs["merge"]

    def queued(self, job):
        return self.slurm("squeue", "-h", "-r", "-j", job, "-o", "%i %T").split("\n")

    def wait_gone(self, job):
        wait_for(f"job {job} to end", lambda: self.queued(job) == [""], 180)

    def test_array_hold_cancel_missing_resubmit(self):
        d = os.path.join(self.tmp, "sweep")
        small = os.path.join(HERE, "small.yaml")
        self.sweep("plan", small, "--out", d)
        out = self.sweep("slurm", d, "--shards", "8", "--submit", "--hold")
        array, merge = self.ids(out)
        self.assertIn("shards 0-7", out)
        held = 3
        for i in range(8):
            if i != held:
                self.slurm("scontrol", "release", f"{array}_{i}")
        wait_for("the released shards", lambda: self.sweep("missing", d).strip() == str(held),
                 180)
        self.slurm("scancel", f"{array}_{held}")
        self.wait_gone(merge)
        self.assertEqual(self.sweep("missing", d).strip(), str(held))
        status = self.sweep("status", d)
        self.assertIn(" 0 failed", status)
        self.assertNotIn(" 0 missing", status)
        with open(os.path.join(d, "slurm", "array.sbatch")) as f:
            script = f.read()
        self.assertIn('--shard "$SLURM_ARRAY_TASK_ID" --of 8', script)
        self.assertIn("--cpus-per-task=1", script)
        out = self.sweep("slurm", d, "--shards", "8", "--submit")
        array2, merge2 = self.ids(out)
        self.assertIn(f"shards {held}", out)
        self.wait_gone(merge2)
        self.assertEqual(self.sweep("missing", d).strip(), "")
        self.assertIn("60 done, 0 failed, 0 missing", self.sweep("status", d))
        local = os.path.join(self.tmp, "local")
        self.sweep("local", small, "--out", local, "--jobs", "2", "--no-report")
        with open(os.path.join(d, "summary.csv")) as a, \
                open(os.path.join(local, "summary.csv")) as b:
            self.assertEqual(a.read(), b.read())


if __name__ == "__main__":
    unittest.main()
