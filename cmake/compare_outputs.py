#!/usr/bin/python3
"""Check that a build of auvlos flies every scenario as a baseline build did.

For a change that must not alter behaviour (a refactoring), or that only adds to the records
(a new log column, a new summary figure, a new KPI): run every scenario in scenarios/ with
auvsim and one campaign with auvcampaign, each into a folder, and compare the folder with one
made the same way by the baseline build (usually main before the change).

Debian's /usr/bin/python3, standard library only. Run from anywhere; the scenarios are flown
from the top of the repository (so `scenario_file` in scenario.json reads
`scenarios/<name>.yaml` in both folders).

Usage:
  # 1. the baseline, with a build of main (worktree or checkout of main):
  /usr/bin/python3 cmake/compare_outputs.py --build build/release --out /tmp/base
  # 2. the candidate, flown with the build of the change and compared:
  /usr/bin/python3 cmake/compare_outputs.py --build build/release --out /tmp/new --baseline /tmp/base
  # or compare two folders already made:
  /usr/bin/python3 cmake/compare_outputs.py --candidate /tmp/new --baseline /tmp/base
  # a change that adds columns or keys:
  ... --allow-added

What is flown (the folder layout):
  <out>/<scenario>/         auvsim scenarios/<scenario>.yaml --out <out>/<scenario> --no-plots -q
  <out>/campaign_three_wp/  auvcampaign scenarios/three_wp.yaml --runs 20 --out ... --no-plots --quiet

What must be equal, per scenario folder and the campaign folder:
  log.csv        byte for byte; with --allow-added: every baseline column, by name, with the
                 same text in every row, and the same rows; added columns are listed
  summary.json   every key but wall_time_s and real_time_factor (measured, not simulated);
                 with --allow-added, keys the baseline lacks are listed, not refused
  kpi.csv        as log.csv
  scenario.json, campaign.json
                 as summary.json; with --allow-added, scenario_hash may differ (the hash covers
                 every key of the resolved scenario, so a new scenario key changes it)
Numbers are compared as the files spell them (JSON values after parsing), never within a
tolerance: the simulator is deterministic and the same inputs give the same bits.

Exit code: 0 equal (added columns and keys allowed with --allow-added), 1 a difference (each
one printed), 2 a usage problem (no such build, a tool that failed to run, an output folder
that is not empty).
"""

import argparse
import csv
import io
import json
import os
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CAMPAIGN = "campaign_three_wp"
CAMPAIGN_SCENARIO = "scenarios/three_wp.yaml"
CAMPAIGN_RUNS = "20"
MEASURED_KEYS = {"wall_time_s", "real_time_factor"}  # wall-clock figures, differ run to run
CSV_FILES = ("log.csv", "kpi.csv")
JSON_FILES = ("summary.json", "scenario.json", "campaign.json")


class UsageError(Exception):
    pass


def scenario_names():
    folder = os.path.join(REPO, "scenarios")
    return sorted(f[:-5] for f in os.listdir(folder) if f.endswith(".yaml"))


def tool(build, rel):
    path = os.path.join(os.path.abspath(build), rel)
    if not os.access(path, os.X_OK):
        raise UsageError(f"{path}: not found or not executable (build it first)")
    return path


def run_tool(argv):
    """Run one tool from the top of the repository; exit codes 0 and 1 are mission outcomes."""
    done = subprocess.run(argv, cwd=REPO, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if done.returncode not in (0, 1):
        raise UsageError(f"{' '.join(argv)}: exit code {done.returncode}: {done.stderr.strip()}")


def fly(build, out):
    if os.path.isdir(out) and os.listdir(out):
        raise UsageError(f"{out}: not empty (give a new folder)")
    os.makedirs(out, exist_ok=True)
    auvsim = tool(build, "apps/auvsim/auvsim")
    auvcampaign = tool(build, "apps/campaign/auvcampaign")
    for name in scenario_names():
        run_tool([auvsim, f"scenarios/{name}.yaml", "--out", os.path.join(out, name), "--no-plots", "-q"])
    run_tool([auvcampaign, CAMPAIGN_SCENARIO, "--runs", CAMPAIGN_RUNS, "--out", os.path.join(out, CAMPAIGN),
              "--no-plots", "--quiet"])


def read_csv(path):
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(io.StringIO(f.read())))
    if not rows:
        return [], []
    return rows[0], rows[1:]


def compare_csv(base_path, cand_path, allow_added, where, problems, notes):
    with open(base_path, "rb") as f:
        base_bytes = f.read()
    with open(cand_path, "rb") as f:
        cand_bytes = f.read()
    if base_bytes == cand_bytes:
        return
    base_head, base_rows = read_csv(base_path)
    cand_head, cand_rows = read_csv(cand_path)
    if not allow_added:
        if base_head != cand_head:
            problems.append(f"{where}: header differs: {describe_columns(base_head, cand_head)}")
            return
        problems.append(f"{where}: {first_row_difference(base_head, base_rows, cand_head, cand_rows)}")
        return
    missing = [c for c in base_head if c not in cand_head]
    if missing:
        problems.append(f"{where}: columns gone: {', '.join(missing)}")
        return
    added = [c for c in cand_head if c not in base_head]
    if added:
        notes.append(f"{where}: added columns: {', '.join(added)}")
    difference = first_row_difference(base_head, base_rows, cand_head, cand_rows)
    if difference:
        problems.append(f"{where}: {difference}")


def describe_columns(base_head, cand_head):
    gone = [c for c in base_head if c not in cand_head]
    added = [c for c in cand_head if c not in base_head]
    parts = []
    if gone:
        parts.append("gone " + ", ".join(gone))
    if added:
        parts.append("added " + ", ".join(added))
    if not parts:
        parts.append("same columns in another order")
    return "; ".join(parts)


def first_row_difference(base_head, base_rows, cand_head, cand_rows):
    """The first cell of a baseline column that differs, or '' (rows compared by column name)."""
    if len(base_rows) != len(cand_rows):
        return f"{len(cand_rows)} rows, the baseline has {len(base_rows)}"
    at = {name: cand_head.index(name) for name in base_head}
    for i, (b, c) in enumerate(zip(base_rows, cand_rows)):
        if len(b) != len(base_head) or len(c) != len(cand_head):
            return f"row {i + 2}: {len(c)} cells for {len(cand_head)} columns"
        for k, name in enumerate(base_head):
            if b[k] != c[at[name]]:
                return f"row {i + 2}, column {name}: {c[at[name]]} (baseline {b[k]})"
    if base_head == cand_head:
        return "same cells, other bytes (line ends or quoting)"
    return ""


def compare_json(base, cand, allow_added, where, skip, problems, notes):
    if isinstance(base, dict) and isinstance(cand, dict):
        for key, value in base.items():
            if key in skip:
                continue
            if key not in cand:
                problems.append(f"{where}.{key}: gone")
                continue
            compare_json(value, cand[key], allow_added, f"{where}.{key}", set(), problems, notes)
        added = [k for k in cand if k not in base and k not in skip]
        if added:
            (notes if allow_added else problems).append(f"{where}: added keys: {', '.join(added)}")
    elif isinstance(base, list) and isinstance(cand, list):
        if len(base) != len(cand):
            problems.append(f"{where}: {len(cand)} items, the baseline has {len(base)}")
            return
        for i, (b, c) in enumerate(zip(base, cand)):
            compare_json(b, c, allow_added, f"{where}[{i}]", set(), problems, notes)
    elif base != cand or type(base) is not type(cand):
        problems.append(f"{where}: {json.dumps(cand)} (baseline {json.dumps(base)})")


def compare_folder(base_dir, cand_dir, name, allow_added, problems, notes):
    for file in CSV_FILES + JSON_FILES:
        base_path = os.path.join(base_dir, file)
        cand_path = os.path.join(cand_dir, file)
        where = f"{name}/{file}"
        if not os.path.exists(base_path):
            if os.path.exists(cand_path):
                notes.append(f"{where}: not in the baseline")
            continue
        if not os.path.exists(cand_path):
            problems.append(f"{where}: missing")
            continue
        if file in CSV_FILES:
            compare_csv(base_path, cand_path, allow_added, where, problems, notes)
            continue
        with open(base_path, encoding="utf-8") as f:
            base = json.load(f)
        with open(cand_path, encoding="utf-8") as f:
            cand = json.load(f)
        skip = set(MEASURED_KEYS)
        if allow_added and "scenario_hash" in base and base.get("scenario_hash") != cand.get("scenario_hash"):
            skip.add("scenario_hash")
            notes.append(f"{where}: scenario_hash {cand.get('scenario_hash')} (baseline {base['scenario_hash']})")
        compare_json(base, cand, allow_added, where, skip, problems, notes)


def compare(base, cand, allow_added):
    problems, notes = [], []
    base_names = sorted(d for d in os.listdir(base) if os.path.isdir(os.path.join(base, d)))
    cand_names = sorted(d for d in os.listdir(cand) if os.path.isdir(os.path.join(cand, d)))
    for name in base_names:
        if name not in cand_names:
            problems.append(f"{name}: missing")
            continue
        compare_folder(os.path.join(base, name), os.path.join(cand, name), name, allow_added, problems, notes)
    for name in cand_names:
        if name not in base_names:
            notes.append(f"{name}: not in the baseline")
    for n in notes:
        print(f"note: {n}")
    for p in problems:
        print(f"DIFFERENT: {p}")
    verdict = "equal" if not problems else f"{len(problems)} difference(s)"
    print(f"compare_outputs: {len(base_names)} folders of {base} against {cand}: {verdict}"
          f"{' (added columns and keys allowed)' if allow_added else ''}")
    return 0 if not problems else 1


def main():
    parser = argparse.ArgumentParser(description="Fly every scenario and a campaign with a build and compare "
                                                 "the outputs with a baseline folder (see the file's header).")
    parser.add_argument("--build", help="build tree with apps/auvsim/auvsim and apps/campaign/auvcampaign")
    parser.add_argument("--out", help="new folder the build's outputs go to (with --build)")
    parser.add_argument("--candidate", help="compare this folder, already made, instead of flying")
    parser.add_argument("--baseline", help="folder made the same way by the baseline build")
    parser.add_argument("--allow-added", action="store_true",
                        help="accept columns and keys the baseline lacks (listed), every old one still equal")
    args = parser.parse_args()
    try:
        if args.candidate:
            if args.build or args.out:
                raise UsageError("--candidate compares a folder already made: no --build or --out")
            if not args.baseline:
                raise UsageError("--candidate needs --baseline")
            cand = args.candidate
        else:
            if not args.build or not args.out:
                raise UsageError("give --build and --out (and --baseline to compare), or --candidate and --baseline")
            fly(args.build, args.out)
            cand = args.out
            print(f"compare_outputs: flew {len(scenario_names())} scenarios and {CAMPAIGN} into {cand}")
        if not args.baseline:
            return 0
        for folder in (args.baseline, cand):
            if not os.path.isdir(folder):
                raise UsageError(f"{folder}: no such folder")
        return compare(args.baseline, cand, args.allow_added)
    except UsageError as e:
        print(f"compare_outputs: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
