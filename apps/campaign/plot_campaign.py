"""Histograms of a Monte-Carlo campaign: plot_campaign.py OUT_DIR

Reads OUT_DIR/kpi.csv (written by auvcampaign) and draws OUT_DIR/histograms.png: mission
time of the completed runs, cross-track RMS and maximum after capture, and the final
position error, with the success rate in the title. Without matplotlib it prints a note
and exits 0 (the tables are the campaign's result; the figure is a view of them).
"""
import csv
import math
import os
import sys


def main(argv):
    if len(argv) != 2:
        print("usage: plot_campaign.py OUT_DIR", file=sys.stderr)
        return 2
    out_dir = argv[1]
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("plot_campaign.py: matplotlib not available, histograms skipped")
        return 0
    with open(os.path.join(out_dir, "kpi.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        print("plot_campaign.py: no runs in kpi.csv, histograms skipped")
        return 0

    def finite(key, only_reached=False):
        values = []
        for r in rows:
            if only_reached and r["reached"] != "1":
                continue
            v = float(r[key])
            if math.isfinite(v):
                values.append(v)
        return values

    panels = [
        ("time_s", "mission time (completed runs) [s]", True),
        ("cross_track_rms_m", "cross-track RMS after capture [m]", False),
        ("cross_track_max_m", "max |cross-track| after capture [m]", False),
        ("final_position_error_m", "final position error [m]", False),
    ]
    reached = sum(1 for r in rows if r["reached"] == "1")
    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    for ax, (key, label, only_reached) in zip(axes.flat, panels):
        values = finite(key, only_reached)
        if values:
            ax.hist(values, bins=min(40, max(5, int(math.sqrt(len(values))))), color="tab:blue", alpha=0.8)
        else:
            ax.text(0.5, 0.5, "no values", ha="center", va="center", transform=ax.transAxes)
        ax.set_xlabel(label)
        ax.set_ylabel("runs")
        ax.grid(True, alpha=0.3)
    fig.suptitle("%d runs, %d reached (%.1f %%)" % (len(rows), reached, 100.0 * reached / len(rows)))
    fig.tight_layout()
    path = os.path.join(out_dir, "histograms.png")
    fig.savefig(path, dpi=100)
    print("plots      %s" % path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
