#!/usr/bin/python3
"""A campaign on a real single-node Slurm cluster, as docs/slurm.md tells users to run it.

  check_slurm.py AUVCAMPAIGN SCENARIO.yaml SOURCE_DIR WORK_DIR

Starts munged, slurmctld and slurmd in the foreground with a minimal slurm.conf of its own
(ports, state and socket in a private folder), submits docs/slurm/submit.sh: a 4-task job
array of shards whose runs all end at their time limit (failed runs are results: the shards
exit 0, so the afterok merge runs), then the merge; checks that the merged files equal one
unsharded run's byte for byte; stops the three daemons by their PIDs.
Exit 0 pass, 1 fail, 77 skipped (the Slurm or MUNGE programs are not installed: cmake/deps.sh
slurm).
"""

import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time

SKIP = 77
PROGRAMS = ("munged", "mungekey", "slurmctld", "slurmd", "sbatch", "scontrol", "sinfo")
RUNS, SHARDS = 24, 4
FLAGS = ["--seed", "3", "--set", "sim.t_max_s=30", "--threads", "1"]
TERMINAL = ("COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY", "BOOT_FAIL", "DEADLINE",
            "PREEMPTED")


def program(name):
    return shutil.which(name) or shutil.which(name, path="/usr/sbin:/sbin:/usr/bin")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for(what, probe, daemons, limit_s=120):
    """Poll `probe` until it returns a value; fail if a daemon died or after limit_s."""
    deadline = time.monotonic() + limit_s
    while time.monotonic() < deadline:
        for name, p in daemons:
            if p.poll() is not None:
                raise RuntimeError(f"{name} exited ({p.returncode}) while waiting for {what}")
        value = probe()
        if value:
            return value
        time.sleep(0.5)
    raise RuntimeError(f"gave up waiting for {what}")


def main(argv):
    exe, scenario, src, work = argv
    missing = [p for p in PROGRAMS if not program(p)]
    if missing:
        print(f"skipped: {', '.join(missing)} not installed (Debian slurm-wlm/slurmctld, slurmd, slurm-client, munge:"
              " bash cmake/deps.sh slurm)")
        return SKIP
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    run_dir = tempfile.mkdtemp(prefix="auvlos_slurm_")  # short paths for the sockets
    user = subprocess.run(["id", "-un"], capture_output=True, text=True, check=True).stdout.strip()
    host = socket.gethostname().split(".")[0]
    cpus = len(os.sched_getaffinity(0))
    key, sock = os.path.join(run_dir, "munge.key"), os.path.join(run_dir, "munge.sock")
    conf = os.path.join(run_dir, "slurm.conf")
    for d in ("state", "spool"):
        os.makedirs(os.path.join(run_dir, d))
    with open(conf, "w", encoding="utf-8") as f:
        f.write(f"""ClusterName=auvlostest
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
SlurmUser={user}
SlurmdUser={user}
AuthType=auth/munge
AuthInfo=socket={sock}
CredType=cred/munge
StateSaveLocation={run_dir}/state
SlurmdSpoolDir={run_dir}/spool
SlurmctldPidFile={run_dir}/slurmctld.pid
SlurmdPidFile={run_dir}/slurmd.pid
SlurmctldLogFile={run_dir}/slurmctld.log
SlurmdLogFile={run_dir}/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SlurmdParameters=config_overrides
ReturnToService=2
MpiDefault=none
MinJobAge=600
NodeName={host} NodeAddr=127.0.0.1 CPUs={cpus} State=UNKNOWN
PartitionName=test Nodes={host} Default=YES MaxTime=INFINITE State=UP
""")
    env = dict(os.environ, SLURM_CONF=conf, AUVCAMPAIGN=exe)
    daemons = []
    try:
        subprocess.run([program("mungekey"), "--create", f"--keyfile={key}"], check=True, capture_output=True)
        os.chmod(key, 0o600)
        daemons.append(("munged", subprocess.Popen(
            [program("munged"), "--foreground", "--force", f"--key-file={key}", f"--socket={sock}",
             f"--pid-file={run_dir}/munged.pid", f"--log-file={run_dir}/munged.log",
             f"--seed-file={run_dir}/munged.seed"], env=env)))
        wait_for("the MUNGE socket", lambda: os.path.exists(sock), daemons)
        daemons.append(("slurmctld", subprocess.Popen([program("slurmctld"), "-D", "-i", "-f", conf], env=env)))
        daemons.append(("slurmd", subprocess.Popen([program("slurmd"), "-D", "-f", conf, "-N", host], env=env)))

        def node_idle():
            r = subprocess.run([program("sinfo"), "-h", "-o", "%T"], capture_output=True, text=True, env=env)
            return r.returncode == 0 and r.stdout.strip().startswith("idle")
        wait_for("the node to be idle", node_idle, daemons)

        root = os.path.join(work, "campaign")
        r = subprocess.run(["bash", os.path.join(src, "docs", "slurm", "submit.sh"), scenario, str(RUNS),
                            str(SHARDS), root, *FLAGS], capture_output=True, text=True, env=env, cwd=work)
        if r.returncode != 0:
            raise RuntimeError(f"submit.sh: exit {r.returncode}: {r.stderr}")
        ids = dict(line.split() for line in r.stdout.splitlines())

        def merge_state():
            q = subprocess.run([program("scontrol"), "show", "job", ids["merge"]], capture_output=True, text=True,
                               env=env)
            for word in q.stdout.split():
                if word.startswith("JobState=") and word.split("=", 1)[1] in TERMINAL:
                    return word.split("=", 1)[1]
            return None
        state = wait_for("the merge job", merge_state, daemons, limit_s=280)
        logs = "".join(open(os.path.join(root, "logs", n), encoding="utf-8", errors="replace").read()
                       for n in sorted(os.listdir(os.path.join(root, "logs"))))
        if state != "COMPLETED":
            raise RuntimeError(f"the merge job ended {state}; job logs:\n{logs}")

        whole = os.path.join(work, "whole")
        r = subprocess.run([exe, scenario, "--runs", str(RUNS), *FLAGS, "--out", whole, "--no-plots", "--quiet"],
                           capture_output=True, text=True)
        if r.returncode != 0:
            raise RuntimeError(f"unsharded campaign: exit {r.returncode}: {r.stderr}")
        failed = []
        for name in ("kpi.csv", "summary.json", "campaign.json"):
            with open(os.path.join(whole, name), "rb") as a, open(os.path.join(root, "merged", name), "rb") as b:
                if a.read() != b.read():
                    failed.append(name)
        with open(os.path.join(whole, "kpi.csv"), encoding="utf-8") as f:
            rows = f.read().splitlines()[1:]
        if len(rows) != RUNS or any(",time_limit," not in row for row in rows):
            failed.append("kpi.csv: expected every run to end at its time limit")
        if failed:
            print("FAIL: the Slurm campaign differs from the unsharded run:", ", ".join(failed))
            return 1
        print(f"slurm: {SHARDS} array tasks and the merge equal the unsharded campaign ({RUNS} runs)")
        return 0
    except (RuntimeError, subprocess.CalledProcessError, OSError) as exc:
        print(f"FAIL: {exc}")
        for name in ("munged.log", "slurmctld.log", "slurmd.log"):
            path = os.path.join(run_dir, name)
            if os.path.exists(path):
                print(f"--- {name} (last lines)")
                print("".join(open(path, encoding="utf-8", errors="replace").readlines()[-15:]))
        return 1
    finally:
        for name, p in reversed(daemons):  # each stopped by its own PID
            if p.poll() is None:
                p.terminate()
                try:
                    p.wait(timeout=30)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait()
        shutil.rmtree(run_dir, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
