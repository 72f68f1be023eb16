#!/usr/bin/python3
"""A campaign stopped by SIGTERM keeps its finished runs and --resume completes it to the
unsharded run's files byte for byte; progress lines in a batch log; --threads follows the
CPU affinity mask and SLURM_CPUS_PER_TASK. Run by ctest (tests/campaign/CMakeLists.txt):

  check_resume.py AUVCAMPAIGN SCENARIO.yaml WORK_DIR

Exit 0 pass, 1 fail (the reasons printed). Nothing here waits on a clock: the signal is sent
once the campaign has reported progress, and the campaign is far from done by then.
"""

import os
import shutil
import signal
import subprocess
import sys

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def main(argv):
    exe, scenario, work = argv
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    # 40 runs of 60 s: enough for progress at 10 % steps and a stop well before the end, and
    # quick in the sanitizer build too (about 100 runs are flown in all).
    runs = 40
    common = [exe, scenario, "--runs", str(runs), "--seed", "5", "--set", "sim.t_max_s=60", "--no-plots"]

    whole = os.path.join(work, "whole")
    r = subprocess.run(common + ["--threads", "2", "--out", whole], capture_output=True, text=True)
    check(r.returncode == 0, f"whole campaign: exit {r.returncode}: {r.stderr}")
    check(f"auvcampaign: {runs // 2}/{runs} runs (50 %)" in r.stderr and f"auvcampaign: {runs}/{runs} runs (100 %)" in r.stderr,
          f"no progress lines on a stderr that is not a terminal:\n{r.stderr}")
    check(not os.path.exists(os.path.join(whole, "kpi.partial.csv")), "kpi.partial.csv left in a finished campaign")

    # SIGTERM once 10 % is done, with one thread: most runs are still to fly.
    part = os.path.join(work, "part")
    p = subprocess.Popen(common + ["--threads", "1", "--out", part], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    for line in p.stderr:
        if "runs (10 %)" in line:
            p.send_signal(signal.SIGTERM)
            break
    _, err = p.communicate()
    check(p.returncode == 1, f"stopped campaign: exit {p.returncode} (expected 1): {err}")
    check("--resume" in err, f"the stopped campaign does not say how to continue: {err}")
    kept = os.path.join(part, "kpi.partial.csv")
    with open(kept, encoding="utf-8") as f:
        rows = f.read().splitlines()[1:]
    check(runs // 10 <= len(rows) < runs, f"the stopped campaign kept {len(rows)} of {runs} runs")
    check(not os.path.exists(os.path.join(part, "kpi.csv")), "a stopped campaign wrote kpi.csv")
    # A later SIGKILL cuts a line short: the resume drops it. The tracks file too, and a
    # track of a run whose row was not kept (killed between the two) is flown again, once.
    with open(kept, "a", encoding="utf-8") as f:
        f.write("99,12345,0.1")
    kept_tracks = os.path.join(part, "tracks.partial.csv")
    check(os.path.exists(kept_tracks), "the stopped campaign kept no tracks.partial.csv")
    with open(kept_tracks, "a", encoding="utf-8") as f:
        f.write(f"{runs - 1},0.00,1.00,2.00,3.00,0.00\n{runs - 1},5.00,1.")

    # --resume with another campaign's command is refused; with the same it completes.
    r = subprocess.run([exe, scenario, "--runs", str(runs), "--seed", "6", "--set", "sim.t_max_s=60", "--no-plots",
                        "--out", part, "--resume"],
                       capture_output=True, text=True)
    check(r.returncode == 2 and "another campaign" in r.stderr, f"resume of another campaign: {r.returncode} {r.stderr}")
    r = subprocess.run(common + ["--threads", "2", "--out", part, "--resume"], capture_output=True, text=True)
    check(r.returncode == 0, f"resumed campaign: exit {r.returncode}: {r.stderr}")
    for name in ("kpi.csv", "summary.json", "campaign.json", "tracks.csv"):
        with open(os.path.join(whole, name), "rb") as a, open(os.path.join(part, name), "rb") as b:
            check(a.read() == b.read(), f"{name} of the resumed campaign differs from the whole run's")
    check(not os.path.exists(kept), "kpi.partial.csv left after the resume")
    check(not os.path.exists(kept_tracks), "tracks.partial.csv left after the resume")
    with open(os.path.join(whole, "tracks.csv"), encoding="utf-8") as f:
        lines = f.read().splitlines()
    # 60 s at one sample every 5 s: t = 0, 5, ..., 60 (the last sample) for each of the runs.
    check(lines[0] == "run,t_s,x_m,y_m,z_m,y_e_m" and len(lines) == 1 + runs * 13,
          f"tracks.csv: {len(lines) - 1} samples of {runs} runs, expected 13 each")
    check([float(line.split(",")[1]) for line in lines[1:14]] == [5.0 * k for k in range(13)],
          f"the first run's samples are not every 5 s: {lines[1:14]}")

    # Threads: the affinity mask, and SLURM_CPUS_PER_TASK.
    small = [exe, scenario, "--runs", "2", "--set", "sim.t_max_s=5", "--no-plots"]
    one_cpu = sorted(os.sched_getaffinity(0))[:1]
    r = subprocess.run(small + ["--out", os.path.join(work, "t1")], capture_output=True, text=True,
                       preexec_fn=lambda: os.sched_setaffinity(0, one_cpu))
    check("threads    1\n" in r.stdout, f"one CPU in the affinity mask, but: {r.stdout}")
    env = dict(os.environ, SLURM_CPUS_PER_TASK="1")
    r = subprocess.run(small + ["--out", os.path.join(work, "t2")], capture_output=True, text=True, env=env)
    check("threads    1\n" in r.stdout, f"SLURM_CPUS_PER_TASK=1, but: {r.stdout}")

    print("all passed" if not failures else f"FAILED {len(failures)}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
