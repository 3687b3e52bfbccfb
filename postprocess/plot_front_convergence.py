"""The failure front of several runs of one scene side by side: how it moves with the spacing.

    xvfb-run -a pvpython postprocess/plot_front_convergence.py RUN_DIR [RUN_DIR ...] --out FIG.png
        [--time 20us] [--body target] [--threshold 0.99] [--origin-velocity 0]
        [--labels A,B,...] [--reference TIME,LENGTH[,LABEL]] [--width double|single|INCHES]

(Also runs under Debian's /usr/bin/python3 with numpy and matplotlib.)

For each run (typically one scene at several `scene.spacing`), failure_front.py's series
(same definitions, same --body, --threshold and --origin-velocity) give
  left panel   failed_length (solid: the failed volume as the length of a wholly failed body)
               and front_connected (dashed: the far end of the failed zone attached to the
               face) against time;
  right panel  the failed fraction of each lattice column's volume against its distance
               from the origin plane, at the frame nearest --time (default: each run's last).
Labels default to "Δ = <spacing>". Prints, per run, at that frame: the spacing, the time,
front_connected, front_section and failed_length (mm), and for the runs after the first the
difference of failed_length and front_connected from the previous run.
Exit status: 0 done; 1 bad run directory or arguments.
"""

from __future__ import annotations

import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # failure_front, figure_style, shard_run

import failure_front as ff  # noqa: E402
import figure_style as fs  # noqa: E402
import shard_run  # noqa: E402


def run_data(run_dir: str, body: str, threshold: float, origin_velocity: float, time: float | None) -> dict:
    """failure_front's series of a run and its failed-fraction profile at the frame nearest `time`."""
    run = shard_run.Run(run_dir)
    series = ff.front_series(run, body, threshold, origin_velocity)
    if series["time"].size == 0:
        raise shard_run.RunError(f"{run.pvd} lists no frames")
    k = len(series["time"]) - 1 if time is None else run.nearest_index(time)
    f = run.frame(k)
    sel = f.arrays["body"] == run.body_index(body)
    dist, frac = ff.section_profile(f, sel, threshold, run.layers(body), run.geometry == "axisymmetric",
                                    origin_velocity)
    try:
        spacing = run.spacing
    except shard_run.RunError:
        spacing = math.nan
    return {"dir": run_dir, "series": series, "frame": k, "time": series["time"][k], "dist": dist,
            "frac": frac, "spacing": spacing}


def plot(path: str, runs: list[dict], labels: list[str], reference, width) -> None:
    fs.apply()
    import matplotlib.pyplot as plt

    w = fs.width(width)
    fig, (a, b) = plt.subplots(1, 2, figsize=(w, 0.36 * w + 0.6))
    for i, (r, label) in enumerate(zip(runs, labels)):
        c = f"C{i % 10}"
        t = r["series"]["time"] * 1e6
        a.plot(t, r["series"]["failed_length"] * 1e3, "-", color=c, lw=1.4, label=label)
        a.plot(t, r["series"]["front_connected"] * 1e3, "--", color=c, lw=0.9)
        b.plot(r["dist"] * 1e3, r["frac"], "-", color=c, lw=1.0, label=label)
    a.plot([], [], "-", color="0.3", lw=1.4, label="failed length")
    a.plot([], [], "--", color="0.3", lw=0.9, label="attached zone's far end")
    ff.time_axes(a, reference)
    a.legend(fontsize=fs.FONT_PT - 2)
    times = sorted({round(r["time"] * 1e6, 3) for r in runs})
    b.set_title("at " + ", ".join(f"{x:g}" for x in times) + " µs")
    b.set_xlabel("distance from the impact plane (mm)")
    b.set_ylabel("failed fraction of the section")
    b.set_xlim(left=0)
    b.set_ylim(-0.02, 1.02)
    b.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dirs", nargs="+")
    ap.add_argument("--out", required=True, help="PNG file")
    ap.add_argument("--time", help="profile and table at the frame nearest this time (default: each run's last)")
    ap.add_argument("--body", default="target")
    ap.add_argument("--threshold", type=float, default=0.99, help="D at or above which a particle is failed")
    ap.add_argument("--origin-velocity", type=float, default=0.0,
                    help="measure from the plane x = V t moving at V m/s (default 0: the plane x = 0)")
    ap.add_argument("--labels", help="comma-separated, one per run (default: the spacing)")
    ap.add_argument("--reference", help="a point to mark: TIME,LENGTH[,LABEL], e.g. '20us,28mm,paper'")
    ap.add_argument("--width", default="double", help="double (7.2 in, default), single or inches")
    a = ap.parse_args(argv)
    try:
        if not 0 < a.threshold <= 1:
            raise ValueError(f"--threshold {a.threshold} is not in (0, 1]")
        time = shard_run.parse_time(a.time) if a.time else None
        reference = ff.parse_reference(a.reference) if a.reference else None
        runs = [run_data(d, a.body, a.threshold, a.origin_velocity, time) for d in a.run_dirs]
        labels = a.labels.split(",") if a.labels else [f"Δ = {r['spacing'] * 1e3:g} mm" for r in runs]
        if len(labels) != len(runs):
            raise ValueError(f"--labels: {len(labels)} labels for {len(runs)} runs")
    except (shard_run.RunError, ValueError) as e:
        print(f"plot_front_convergence: {e}", file=sys.stderr)
        return 1

    def mm(v):
        return "none" if not math.isfinite(v) else f"{v * 1e3:.2f} mm"

    prev = None
    for r, label in zip(runs, labels):
        s, k = r["series"], r["frame"]
        line = (f"{label}: t = {shard_run.format_time(r['time'])}  front_connected {mm(s['front_connected'][k])}  "
                f"front_section {mm(s['front_section'][k])}  failed_length {mm(s['failed_length'][k])}")
        if prev is not None:
            line += (f"  (from the previous run: failed_length {mm(s['failed_length'][k] - prev[0])}, "
                     f"front_connected {mm(s['front_connected'][k] - prev[1])})")
        print(line)
        prev = (s["failed_length"][k], s["front_connected"][k])
    plot(a.out, runs, labels, reference, a.width)
    print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
