#!/usr/bin/python3
"""Rewrite the figure tables of the docs from the commands that measure them.

  python3 cmake/figures.py [--check] [--build-root build] [--campaign]

Each table lives between two markers in a Markdown file:
  <!-- figures:NAME (cmake/figures.py) -->
  | ... the table ... |
  <!-- /figures:NAME -->
and is made here from measured values, never typed in:

  firmware, firmware-summary   the figures the firmware builds measure (`ctest -R figures`
                               in build/fw-m4 and build/fw-m7 writes apps/firmware/
                               figures_<target>.txt: core .text/.data/.bss from
                               arm-none-eabi-size, -fstack-usage frames, painted stack and
                               instructions per tick under QEMU -icount). Deterministic:
                               the same sources and toolchain give the same numbers.
  firmware-closed-loop         instructions per tick in the closed loop (three_wp flown
                               through the firmware-in-the-loop images, check_fil.py) next to
                               the open-loop table's; deterministic as well (-icount).
  campaign-time                with --campaign: CPU time of 1000 runs of three_wp
                               (build/release/apps/campaign/auvcampaign), measured now.
                               Not deterministic: never checked.

Without --check the files are rewritten; with --check nothing is written and the exit code
is 1 when a deterministic table differs from what the builds measure (CI, cmake/check.sh),
0 when all agree. A table whose measurements are missing (no firmware build) is left as it
is, with a note; --check then fails, so CI cannot pass without measuring.
"""

import argparse
import os
import re
import resource
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TARGETS = ("m4", "m7")
CAMPAIGN_RUNS = 1000


def read_firmware(build_root):
    """{target: {figure: int}} from build/fw-<t>/apps/firmware/figures_<t>.txt."""
    out = {}
    for t in TARGETS:
        path = os.path.join(build_root, f"fw-{t}", "apps", "firmware", f"figures_{t}.txt")
        if not os.path.exists(path):
            continue
        with open(path, encoding="utf-8") as f:
            out[t] = {m.group(1): int(m.group(2)) for m in re.finditer(r"^  ([a-z_]+) = ([0-9]+)", f.read(), re.M)}
    return out


def ceilings():
    """{target: {figure: int}} from apps/firmware/ceilings.cmake."""
    out = {t: {} for t in TARGETS}
    with open(os.path.join(ROOT, "apps", "firmware", "ceilings.cmake"), encoding="utf-8") as f:
        for m in re.finditer(r"set\(AUVLOS_FW_CEILING_(m[0-9])_([a-z_]+) ([0-9]+)\)", f.read()):
            out[m.group(1)][m.group(2)] = int(m.group(3))
    return out


def firmware_table(fw):
    m4, m7 = fw["m4"], fw["m7"]
    c = ceilings()

    def row(what, key, unit="", goal=""):
        return (f"| {what} | {m4[key]}{unit} | {m7[key]}{unit} | {c['m4'][key]} / {c['m7'][key]} | {goal} |")
    return "\n".join([
        "| figure | M4F float | M7 double | ceiling M4 / M7 | goal (M4) |",
        "|---|---|---|---|---|",
        row("core `.text` of the images' `Mission` (`arm-none-eabi-size -B` of `gnc_core.cpp.obj`: feature set "
            "`GncFeatures`, SMC heading over waypoints; no LQR design, depth hold or vector fields)",
            "min_core_text_bytes", " B", "≤ 16 KiB"),
        row("core `.text` of the full `Mission` (`gnc_core_full.cpp.obj`: every feature, LQR design and depth hold "
            "included, what the C API links)", "core_text_bytes", " B"),
        f"| core `.data` / `.bss` (both cores) | {m4['core_data_bytes'] + m4['min_core_data_bytes']} / "
        f"{m4['core_bss_bytes'] + m4['min_core_bss_bytes']} | {m7['core_data_bytes'] + m7['min_core_data_bytes']} / "
        f"{m7['core_bss_bytes'] + m7['min_core_bss_bytes']} | 0 / 0 | |",
        row("`-fstack-usage`: frame of `Mission::update` (callees excluded)", "stack_static_tick_frame_bytes", " B"),
        row("`-fstack-usage`: largest frame in the images' core (`LosGuidance::updatePrechecked`, the tick's guidance step)", "stack_static_max_frame_bytes",
            " B"),
        row("painted stack high-water of one tick, libm included", "tick_stack_painted_bytes", " B", "≤ 1 KiB"),
        row("instructions per tick, worst row (a row that switches legs)", "tick_instructions_max", "", "≤ 2000"),
        row("instructions per tick, mean of rows", "tick_instructions_mean", "", "≤ 1500"),
    ])


def firmware_summary(fw):
    m4, m7 = fw["m4"], fw["m7"]

    def verdict(ok, yes, no):
        return yes if ok else no
    mean_ok = m4["tick_instructions_mean"] <= 1500
    max_ok = m4["tick_instructions_max"] <= 2000
    return "\n".join([
        "| figure | M4F float | M7 double | goal (M4) |",
        "|---|---|---|---|",
        f"| instructions per tick, mean / worst row (libm included) | {m4['tick_instructions_mean']} / "
        f"{m4['tick_instructions_max']} | {m7['tick_instructions_mean']} / {m7['tick_instructions_max']} | mean ≤ 1500, "
        f"every row ≤ 2000: mean {verdict(mean_ok, 'met', 'not met')}, worst row (a leg switch) "
        f"{verdict(max_ok, 'met', 'not')} |",
        f"| stack of one tick (painted high-water, libm included) | {m4['tick_stack_painted_bytes']} B | "
        f"{m7['tick_stack_painted_bytes']} B | ≤ 1 KiB: {verdict(m4['tick_stack_painted_bytes'] <= 1024, 'met', 'not met')} |",
        f"| core `.text` of the images' `Mission` (the demo's features: SMC heading over waypoints, no LQR design) | "
        f"{m4['min_core_text_bytes']} B | {m7['min_core_text_bytes']} B | ≤ 16 KiB: "
        f"{verdict(m4['min_core_text_bytes'] <= 16384, 'met', 'not met')} |",
        f"| core `.text` of the full `Mission` (every feature, LQR design and depth hold included) | "
        f"{m4['core_text_bytes']} B | {m7['core_text_bytes']} B | |",
        f"| core `.data` / `.bss` | {m4['core_data_bytes']} / {m4['core_bss_bytes']} | "
        f"{m7['core_data_bytes']} / {m7['core_bss_bytes']} | |",
    ])


def firmware_closed_loop(fw):
    m4, m7 = fw["m4"], fw["m7"]
    c = ceilings()

    def row(what, mean, worst):
        return (f"| {what} | {m4[mean]} / {m4[worst]} | {m7[mean]} / {m7[worst]} | "
                f"{c['m4'][mean]} / {c['m4'][worst]} | {c['m7'][mean]} / {c['m7'][worst]} |")
    return "\n".join([
        "| instructions per tick (`Mission::update`, libm included), mean / worst | M4F float | M7 double | "
        "ceilings M4 | ceilings M7 |",
        "|---|---|---|---|---|",
        row("open loop: the 26 rows of the comparison table, each from the same state (`fw_table_*`)",
            "tick_instructions_mean", "tick_instructions_max"),
        row("closed loop: `three_wp` flown through `fw_fil_*` (`auvsim --firmware`) at 50 Hz, "
            "each measured once to one count of the 25 MHz clock (40 instructions)",
            "fil_tick_instructions_mean", "fil_tick_instructions_max"),
        row("closed loop through the C API image `fw_fil_c_*` (every feature, heading law and vertical mode "
            "selected at run time)", "fil_c_tick_instructions_mean", "fil_c_tick_instructions_max"),
    ])


def campaign_time(build_root):
    exe = os.path.join(build_root, "release", "apps", "campaign", "auvcampaign")
    if not os.path.exists(exe):
        return None
    with tempfile.TemporaryDirectory(prefix="auvlos_figures_") as d:
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        subprocess.run([exe, os.path.join(ROOT, "scenarios", "three_wp.yaml"), "--runs", str(CAMPAIGN_RUNS), "--seed", "1",
                        "--no-plots", "--quiet", "--out", d], check=True)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return "\n".join([
        "| what | CPU time | per run |",
        "|---|---|---|",
        f"| `auvcampaign scenarios/three_wp.yaml --runs {CAMPAIGN_RUNS} --seed 1 --no-plots` | {cpu:.1f} s | "
        f"{1000.0 * cpu / CAMPAIGN_RUNS:.0f} ms |",
    ])


FILES = {  # table name -> the files holding it
    "firmware": ["apps/firmware/README.md"],
    "firmware-closed-loop": ["apps/firmware/README.md", "docs/firmware-in-the-loop.md"],
    "firmware-summary": ["README.md"],
    "campaign-time": ["docs/campaigns.md"],
}
DETERMINISTIC = ("firmware", "firmware-summary", "firmware-closed-loop")


def replace_block(text, name, table):
    pattern = re.compile(r"(<!-- figures:" + re.escape(name) + r" [^\n]*-->\n)(.*?)(<!-- /figures:" +
                         re.escape(name) + r" -->)", re.S)
    if not pattern.search(text):
        return None
    return pattern.sub(lambda m: m.group(1) + table + "\n" + m.group(3), text)


def main(argv):
    parser = argparse.ArgumentParser(description="Rewrite (or --check) the measured figure tables of the docs.")
    parser.add_argument("--check", action="store_true", help="write nothing; exit 1 if a table is stale")
    parser.add_argument("--build-root", default=os.path.join(ROOT, "build"), help="where the presets build")
    parser.add_argument("--campaign", action="store_true", help="also time 1000 campaign runs (not checked)")
    args = parser.parse_args(argv)
    fw = read_firmware(args.build_root)
    tables = {}
    if set(fw) == set(TARGETS):
        tables["firmware"] = firmware_table(fw)
        tables["firmware-summary"] = firmware_summary(fw)
        tables["firmware-closed-loop"] = firmware_closed_loop(fw)
    else:
        print(f"figures.py: no figures of {', '.join(t for t in TARGETS if t not in fw)} "
              f"(cmake --preset fw-m4 && cmake --build build/fw-m4 && ctest --test-dir build/fw-m4 -R figures)",
              file=sys.stderr)
    if args.campaign:
        table = campaign_time(args.build_root)
        if table:
            tables["campaign-time"] = table
    stale = []
    for name in DETERMINISTIC:
        if name not in tables:
            stale.append(f"{name} (not measured)")
    for name, table in tables.items():
        for rel in FILES[name]:
            path = os.path.join(ROOT, rel)
            with open(path, encoding="utf-8") as f:
                text = f.read()
            new = replace_block(text, name, table)
            if new is None:
                stale.append(f"{rel}: no block figures:{name}")
            elif new != text:
                if args.check:
                    stale.append(f"{rel}: table {name}")
                else:
                    with open(path, "w", encoding="utf-8") as f:
                        f.write(new)
                    print(f"figures.py: rewrote {name} in {rel}")
    if args.check:
        for s in stale:
            print(f"figures.py: stale: {s} (run python3 cmake/figures.py)", file=sys.stderr)
        return 1 if stale else 0
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
