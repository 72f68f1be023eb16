#!/usr/bin/python3
"""Firmware-in-the-loop checks of a cross build (ctest in build/fw-m4, build/fw-m7): fly a
scenario with `auvsim --firmware IMAGE.elf` and assert the outcome each case derives.

  check_fil.py CASE --auvsim AUVSIM --image ELF --scenario YAML --out DIR [--other-image ELF]
               [--figures FILE]

Every run is an argument vector with a time limit (no shell). Exit status 0 when every
assertion holds, 1 naming each one that does not.
"""

import argparse
import csv
import json
import os
import shutil
import signal
import subprocess
import sys
import time

RUN_LIMIT_S = 600  # any one auvsim run; a hang fails the case instead of the whole ctest

FAILURES = []


def check(ok, what):
    if not ok:
        FAILURES.append(what)
        print("FAILED: " + what)
    else:
        print("ok: " + what)
    return ok


def auvsim(args, out, *extra, expect=None):
    """Run auvsim on the scenario into `out`; return (exit code, stderr, summary or None)."""
    cmd = [args.auvsim, args.scenario, "--out", out, "--no-plots", "-q"] + list(extra)
    t0 = time.monotonic()
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=RUN_LIMIT_S)
    print(f"$ {' '.join(cmd)}  -> exit {p.returncode} in {time.monotonic() - t0:.1f} s")
    if p.stderr.strip():
        print("  stderr: " + p.stderr.strip())
    if expect is not None:
        check(p.returncode == expect, f"exit status {p.returncode} == {expect}")
    path = os.path.join(out, "summary.json")
    summary = json.load(open(path, encoding="utf-8")) if os.path.exists(path) else None
    return p.returncode, p.stderr, summary


def rows(out):
    with open(os.path.join(out, "log.csv"), encoding="utf-8") as f:
        return list(csv.DictReader(f))


def fil(args, name, *extra, expect=0):
    return auvsim(args, os.path.join(args.out, name), "--firmware", args.image, *extra, expect=expect)


def host(args):
    return auvsim(args, os.path.join(args.out, "host"), expect=0)[2]


def like_host(s, h, rms_bound_m):
    """The mission's result as the host run's: status, waypoints, cross-track RMS within a bound."""
    check(s["status"] == h["status"] == "completed", f"status {s['status']} as the host's {h['status']}")
    check(s["waypoints_reached"] == h["waypoints_reached"] == h["waypoints_total"],
          f"waypoints reached {s['waypoints_reached']} = host's {h['waypoints_reached']} of {h['waypoints_total']}")
    check(s["waypoints_passed"] == h["waypoints_passed"] == 0, "no waypoint passed")
    d = abs(s["cross_track_rms_m"] - h["cross_track_rms_m"])
    check(d <= rms_bound_m, f"cross-track RMS {s['cross_track_rms_m']} m vs host {h['cross_track_rms_m']} m: "
                            f"|difference| {d:.3g} m <= {rms_bound_m} m")


def cost_measured(f):
    """The image measured every tick, and no tick came near the default budget."""
    check(f["ticks"] > 0 and f["instructions_min"] > 0, f"every tick measured ({f['ticks']} ticks, "
                                                          f"min {f['instructions_min']} instructions)")
    check(f["instruction_resolution"] == 40, "cost in instructions to one count of the 25 MHz clock (40)")
    # Default budget: sim.dt_s (0.02 s) x 25 MHz = 500000 instructions; the open-loop table's
    # worst row is under 2100: no tick is flagged.
    check(f["budget_instructions"] == 500000 and f["over_budget_ticks"] == 0,
          f"budget {f['budget_instructions']}, {f['over_budget_ticks']} ticks over")


def write_figures(args, f):
    if args.figures:
        with open(args.figures, "w", encoding="utf-8") as out:
            out.write(f"figure {args.figure_prefix}_tick_instructions_mean {round(f['instructions_mean'])}\n")
            out.write(f"figure {args.figure_prefix}_tick_instructions_max {f['instructions_max']}\n")


# --- cases ---------------------------------------------------------------------------------

def case_float_three_wp(args):
    """three_wp through a float image (M4F) completes like the host run.

    Bound on the cross-track RMS: float rounds the position-dependent terms of a tick at
    eps_f |p| = 6e-8 x 600 m = 4e-5 m, a negligible error next to the discrete one: a leg
    switch decided on a float along-track fraction can come one tick earlier or later, which
    shifts the rest of the trajectory along the path by at most u dt = 1.3 m/s x 0.02 s =
    0.026 m. Over three switches the cross-track error differs by at most 3 x 0.026 = 0.078 m
    per tick, and |RMS(a) - RMS(b)| <= max |a - b|: the RMS within 0.1 m of the host's."""
    s = fil(args, "fil")[2]
    h = host(args)
    f = s["firmware"]
    check(f["scalar"] == "float", "the image computes in float")
    like_host(s, h, 0.1)
    cost_measured(f)
    check(f["held_ticks"] == 0 and f["events_total"] == 0, "no link event without an injected fault")
    write_figures(args, f)


def case_double_three_wp(args):
    """three_wp through a double image (M7): its commands equal the host core's on the same samples.

    The propeller command's path has no libm call (feed-forward and PI on the leg speed and the
    surge): it is equal bit for bit on every tick. The fin commands run through atan2 (the two
    LOS corrections), where newlib and glibc differ by 1 ULP on about one call in five: the
    image's and the host's controller states then drift apart by such ULPs. Bound: a 1-ULP
    heading command difference d = ulp(pi) = 4.4e-16 rad enters the heading SMC with a gain of
    about (T/K)(lambda^2 + 2 lambda (K_d + K_sigma/phi)) = 4 x 0.21 = 0.84 and its integral
    with (T/K) lambda^2 (K_d + K_sigma/phi) = 0.04 per rad s; even if every tick's difference
    had the same sign, over the 477 s mission |d rudder| <= d (0.84 + 0.04 x 477) = 9e-15 rad.
    Asserted with a tenfold margin (reference models' overshoot): 1e-13 rad, for both fins; a
    difference in the arithmetic itself (flags, order of operations, a wrong constant) is
    orders larger. The trajectory is then the host's: the RMS within 1e-6 m."""
    s = fil(args, "fil")[2]
    h = host(args)
    f = s["firmware"]
    check(f["scalar"] == "double", "the image computes in double")
    like_host(s, h, 1e-6)
    check(f["command_rpm_ulps_max"] == 0, f"propeller command equal to the host's on every tick "
                                          f"(largest distance {f['command_rpm_ulps_max']} ULP)")
    check(f["command_max_diff_rudder_rad"] <= 1e-13, f"rudder within 1e-13 rad of the host's on every tick "
                                                     f"({f['command_max_diff_rudder_rad']:.3g})")
    check(f["command_max_diff_stern_plane_rad"] <= 1e-13, f"stern plane within 1e-13 rad "
                                                          f"({f['command_max_diff_stern_plane_rad']:.3g})")
    cost_measured(f)
    write_figures(args, f)


def fault_run(args, name, spec):
    rc, err, s = fil(args, name, "--firmware-fault", spec)
    f = s["firmware"]
    check(s["status"] == "completed" and s["waypoints_reached"] == s["waypoints_total"] == 3,
          f"{spec}: the mission completes with every waypoint reached")
    log = rows(os.path.join(args.out, name))
    events = [r for r in log if r["link_event"]]
    return s, f, log, events


def case_fault_drop(args):
    """A NAV frame dropped at 100 s: the image ticks on its previous sample, which its navigation
    check sees as a fix that did not move while the surge (1.3 m/s) says it should (above
    min_moving_speed 0.1 m/s): it dead-reckons exactly that tick; the fix is 0.04 s old, under
    stale_time_s (1 s), so its health stays ok."""
    s, f, log, events = fault_run(args, "drop", "drop@100")
    check(f["dropped"] == 1 and f["events_total"] == 1, "one dropped frame recorded")
    check(s["nav_dead_reckoned_ticks"] == 1 and s["nav_stale_ticks"] == 0, "the image dead-reckoned one tick, "
                                                                           "never stale")
    check(len(events) == 1 and events[0]["t_s"] == "100" and events[0]["link_event"] == "dropped"
          and events[0]["nav_action"] == "dead_reckon" and events[0]["fw_nav_age_ticks"] == "1",
          "the log's row at 100 s: dropped, dead-reckoned on the sample one tick old")
    check(f["crc_errors"] == f["late_samples"] == f["skipped_bytes"] == 0, "nothing refused by the image")
    check(f["held_ticks"] == 0, "every tick's command reached the plant")


def case_fault_late(args):
    """The NAV frame of 100 s arrives after its TICK: the tick runs on the previous sample (dead
    reckoned, as for a drop), the image counts the frame late, the next tick uses the next one."""
    s, f, log, events = fault_run(args, "late", "late@100")
    check(f["late"] == 1 and f["late_samples"] == 1, "one late frame sent, one counted late by the image")
    check(s["nav_dead_reckoned_ticks"] == 1, "the image dead-reckoned the tick the sample missed")
    check(events and events[0]["fw_nav_age_ticks"] == "1", "that tick ran on the sample one tick old")
    after = [r for r in log if abs(float(r["t_s"]) - 100.1) < 1e-9]
    check(after and after[0]["fw_nav_age_ticks"] == "0", "5 ticks later the image runs on fresh samples again")


def case_fault_corrupt(args):
    """One byte of the NAV frame of 100 s corrupted: the image's CRC refuses the frame (once), its
    parser skips the 96 bytes of that frame to the next marker (the TICK's), and the tick runs
    on the previous sample (dead-reckoned)."""
    s, f, log, events = fault_run(args, "corrupt", "corrupt@100")
    check(f["corrupted"] == 1 and f["crc_errors"] == 1 and f["header_errors"] == 0,
          f"one corrupted frame, one CRC refusal by the image ({f['crc_errors']})")
    check(f["skipped_bytes"] == 96, f"the refused NAV frame's 96 bytes skipped ({f['skipped_bytes']})")
    check(s["nav_dead_reckoned_ticks"] == 1, "the image dead-reckoned that tick")


def case_fault_stuck(args):
    """The bus carries nothing from 100 s for 5 s (250 ticks: NAV and COMMAND lost, the clock
    runs): the actuators hold the last command; the image dead-reckons every one of the 250
    ticks and reports stale once its fix is older than stale_time_s = 1 s, i.e. on the ticks
    after the first 50 (fix age k dt > 1 s for k > 50): 200 ticks, one either side by rounding.
    When the bus returns, a NAV frame cut in half comes first: the image's parser takes its
    header, reads 96 bytes into the next frame, refuses the CRC (once) and resynchronises on
    that frame's marker, skipping the 48 bytes of the cut one; the fresh fix (6.5 m from the
    last, within max_speed 3 m/s x 5 s + 2 m) is accepted, no jump."""
    s, f, log, events = fault_run(args, "stuck", "stuck@100+5")
    check(f["stuck_ticks"] == 250 and f["held_ticks"] == 250, f"250 stuck ticks held ({f['stuck_ticks']}, "
                                                                f"{f['held_ticks']})")
    check(s["nav_dead_reckoned_ticks"] == 250, f"the image dead-reckoned all 250 ({s['nav_dead_reckoned_ticks']})")
    check(199 <= s["nav_stale_ticks"] <= 201, f"stale after 1 s: {s['nav_stale_ticks']} of them")
    check(s["nav_jump_ticks"] == 0, "the fix after the outage is accepted, no jump")
    check(f["crc_errors"] == 1 and f["skipped_bytes"] == 48, f"the cut frame: one CRC refusal, 48 bytes skipped "
                                                              f"({f['crc_errors']}, {f['skipped_bytes']})")
    held = [r for r in log if r["link_event"] == "stuck"]
    check(held and all(r["delta_r_cmd_rad"] == held[0]["delta_r_cmd_rad"] for r in held),
          "the rudder command stays at its last value while the bus is down")


def case_fault_reset(args):
    """At 100 s the image hangs (FAULT frame): its watchdog (100 ms, NMI then reset) restarts it;
    the host sees the new HELLO (boot count 2), sets up the rest of the mission from the leg it
    was on, and the plant holds the last command over that one tick. The mission completes."""
    s, f, log, events = fault_run(args, "reset", "reset@100")
    check(f["resets"] == 1 and f["boot_count"] == 2, f"one watchdog reset, the image booted twice "
                                                     f"({f['resets']}, {f['boot_count']})")
    check(f["held_ticks"] == 1, "one held tick")
    check(events and events[0]["link_event"] == "reset" and events[0]["t_s"] == "100", "the reset logged at 100 s")


def case_uart(args):
    """The UART link flies the same ticks as the Ethernet link: 2 s of three_wp (101 ticks; the
    QEMU 7.2 UART takes a byte per event-loop wake-up, so a whole mission is left to Ethernet),
    both logs equal column for column, the instruction counts too (-icount is deterministic)."""
    a = os.path.join(args.out, "uart")
    b = os.path.join(args.out, "ethernet")
    auvsim(args, a, "--firmware", args.image, "--firmware-link", "uart", "--set", "sim.t_max_s=2", expect=1)
    auvsim(args, b, "--firmware", args.image, "--set", "sim.t_max_s=2", expect=1)
    sa, sb = json.load(open(os.path.join(a, "summary.json"))), json.load(open(os.path.join(b, "summary.json")))
    check(sa["status"] == "time_limit" and sa["firmware"]["link"] == "uart" and sa["firmware"]["ticks"] == 101,
          "101 ticks over the UART, to the time limit")
    ra, rb = rows(a), rows(b)
    check(ra == rb, f"the UART run's log equals the Ethernet run's ({len(ra)} rows)")


def case_budget(args):
    """A budget of 1 instruction: every tick the image ran is over it (a tick costs at least one
    count of 40 instructions) and flagged in the log; the default budget flags none."""
    s = fil(args, "budget", "--firmware-budget", "1", "--set", "sim.t_max_s=2", expect=1)[2]
    f = s["firmware"]
    check(f["budget_instructions"] == 1 and f["over_budget_ticks"] == f["ticks"] == 101,
          f"{f['over_budget_ticks']} of {f['ticks']} ticks over a budget of 1")
    log = rows(os.path.join(args.out, "budget"))
    check(all(r["fw_over_budget"] == "1" for r in log), "every logged tick flagged")


def case_no_answer(args):
    """An image that does not speak the link (the example image): no HELLO within the timeout,
    a one-line error, exit 2, QEMU stopped, nothing written."""
    out = os.path.join(args.out, "no_answer")
    t0 = time.monotonic()
    rc, err, s = auvsim(args, out, "--firmware", args.other_image, "--firmware-timeout", "2", expect=2)
    check(time.monotonic() - t0 < 30, "it gives up within the timeout (and QEMU's stop)")
    check("no HELLO from the image" in err and err.count("\n") == 1, "one line naming what is missing")
    check(s is None and not os.path.exists(os.path.join(out, "log.csv")), "no log, no summary")


def children_of(pid):
    """Processes whose parent is `pid` (from /proc/*/stat)."""
    kids = []
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            stat = open(f"/proc/{entry}/stat", encoding="utf-8", errors="replace").read()
        except OSError:
            continue
        fields = stat[stat.rfind(")") + 2:].split()  # after "pid (comm) "
        if len(fields) > 1 and fields[1] == str(pid):
            kids.append(int(entry))
    return kids


def case_sigterm(args):
    """SIGTERM while the image flies: the run stops as interrupted (exit 1, no log), and QEMU,
    auvsim's child, is gone with it."""
    out = os.path.join(args.out, "sigterm")
    cmd = [args.auvsim, args.scenario, "--out", out, "--no-plots", "-q", "--firmware", args.image]
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    qemu = []
    deadline = time.monotonic() + 60
    while not qemu and time.monotonic() < deadline and p.poll() is None:
        time.sleep(0.05)
        qemu = children_of(p.pid)
    time.sleep(1.0)  # into the mission
    p.send_signal(signal.SIGTERM)
    _, err = p.communicate(timeout=60)
    check(bool(qemu), f"QEMU ran as auvsim's child ({qemu})")
    check(p.returncode == 1 and "interrupted" in err, f"exit 1, interrupted (exit {p.returncode}: {err.strip()})")
    time.sleep(0.2)
    check(all(not os.path.exists(f"/proc/{q}") for q in qemu), "QEMU is gone")
    check(not os.path.exists(os.path.join(out, "log.csv")), "no log written")


def case_qemu_killed(args):
    """QEMU killed mid-mission (SIGKILL, as an emulator crash): the host sees its link close,
    ends the run as link_lost (exit 1) with the log and summary written, and says why."""
    out = os.path.join(args.out, "killed")
    cmd = [args.auvsim, args.scenario, "--out", out, "--no-plots", "-q", "--firmware", args.image]
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    qemu = []
    deadline = time.monotonic() + 60
    while not qemu and time.monotonic() < deadline and p.poll() is None:
        time.sleep(0.05)
        qemu = children_of(p.pid)
    time.sleep(2.0)  # past the set-up (about a hundred exchanges), before the end (some seconds)
    for q in qemu:
        os.kill(q, signal.SIGKILL)
    _, err = p.communicate(timeout=60)
    check(bool(qemu), f"QEMU ran as auvsim's child ({qemu})")
    check(p.returncode == 1 and "firmware link lost" in err and "QEMU ended (killed by signal 9)" in err,
          f"exit 1, the link lost, QEMU's end named (exit {p.returncode}: {err.strip()})")
    s = json.load(open(os.path.join(out, "summary.json"), encoding="utf-8"))
    check(s["status"] == "link_lost" and not s["reached"], f"status {s['status']}")
    check(s["firmware"]["events"][-1]["event"] == "link_lost", "the last link event is the loss")
    check(len(rows(out)) > 10, "the log up to the loss is written")


CASES = {
    "float-three-wp": case_float_three_wp,
    "double-three-wp": case_double_three_wp,
    "fault-drop": case_fault_drop,
    "fault-late": case_fault_late,
    "fault-corrupt": case_fault_corrupt,
    "fault-stuck": case_fault_stuck,
    "fault-reset": case_fault_reset,
    "uart": case_uart,
    "budget": case_budget,
    "no-answer": case_no_answer,
    "sigterm": case_sigterm,
    "qemu-killed": case_qemu_killed,
}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case", choices=sorted(CASES))
    ap.add_argument("--auvsim", required=True)
    ap.add_argument("--image", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--other-image", default="")
    ap.add_argument("--figures", default="", help="write the run's instruction figures here")
    ap.add_argument("--figure-prefix", default="fil", help="name prefix of those figures")
    args = ap.parse_args()
    shutil.rmtree(args.out, ignore_errors=True)  # nothing of an earlier run may count
    os.makedirs(args.out)
    CASES[args.case](args)
    if FAILURES:
        print(f"{len(FAILURES)} check(s) failed")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
