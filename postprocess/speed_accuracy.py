"""The speed–accuracy study's figure and advice: error against cost, Pareto front marked.

    /usr/bin/python3 postprocess/speed_accuracy.py [CSV] [--out FILE.png]
        [--cost wall_seconds|particle_steps] [--advice SCENE=TARGET ...]

CSV (default figures/speed_accuracy.csv) is what postprocess/run_speed_accuracy.py writes: one
row per run with at least the columns scene, spacing, reconstruction, jh2_update, cfl,
particles, steps, particle_steps, wall_seconds, error, error_metric, error_unit, is_reference
(SI units: spacing in m, error in error_unit). --out (default: the CSV's name with .png) gets
one panel per scene: error against cost, log-log where the values allow, marker by
reconstruction × jh2_update, points at a CFL other than the default labelled with it, and the
Pareto-optimal points joined and labelled.

Definitions (the functions below; tests/postprocess/check_speed_accuracy.py checks them):
  candidate    a row of the scene with a finite error and a finite, positive cost that is not
               the reference run itself (whose error is 0 by construction; it is drawn as a
               note, not a point).
  Pareto set   the candidates no other candidate dominates; q dominates p if cost_q <= cost_p
               and error_q <= error_p with at least one of them strictly smaller. Two rows
               with the same cost and error are both kept.
  advice       for a target error E, the candidate of least cost with error <= E (ties: the
               smaller error). It is always in the Pareto set. None if no candidate meets E.

--advice SCENE=TARGET (repeatable; TARGET in the scene's error unit, SI: m for the glass front,
m/s for the BC4 velocity history) prints the advised grid point. Cost is wall seconds by
default (what a user waits for; it depends on the machine and its load, and the CSV records
the thread count); --cost particle_steps uses the machine-independent work instead.
Exit status 0; 1 for a missing or malformed CSV or a bad argument.
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import sys

NUMERIC = ["spacing", "cfl", "particles", "steps", "particle_steps", "wall_seconds", "error", "is_reference"]
COSTS = {"wall_seconds": "wall time (s)", "particle_steps": "particle-steps"}
# Marker per (reconstruction, jh2_update): filled for MUSCL, open for first order.
MARKERS = {("muscl", "explicit"): ("o", "C0", True), ("muscl", "iterative"): ("s", "C1", True),
           ("first_order", "explicit"): ("o", "C2", False), ("first_order", "iterative"): ("s", "C3", False)}
DEFAULT_CFL = 0.3
# How an error unit is drawn: SI value × scale, axis unit.
UNIT_DISPLAY = {"m": (1e3, "mm"), "m/s": (1.0, "m/s"), "1": (1.0, "")}
SCENE_ORDER = ["glass", "glass_regularised", "bc4"]


class StudyError(Exception):
    pass


def _number(text: str) -> float:
    try:
        return float(text) if text not in ("", None) else math.nan
    except ValueError:
        return math.nan


def read_rows(path: str) -> list[dict]:
    """The study CSV as dicts; the NUMERIC columns as floats (nan where empty)."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise StudyError(f"cannot read {path}: {e}") from e
    if not rows:
        raise StudyError(f"{path} has no rows")
    missing = [c for c in NUMERIC + ["scene", "reconstruction", "jh2_update"] if c not in rows[0]]
    if missing:
        raise StudyError(f"{path} lacks the column(s) {', '.join(missing)}")
    for r in rows:
        for c in NUMERIC + ["threads"]:
            r[c] = _number(r.get(c))
    return rows


def scenes(rows: list[dict]) -> list[str]:
    """The scenes in the CSV, in SCENE_ORDER first."""
    seen = list(dict.fromkeys(r["scene"] for r in rows))
    return sorted(seen, key=lambda s: (SCENE_ORDER.index(s) if s in SCENE_ORDER else len(SCENE_ORDER), s))


def candidates(rows: list[dict], scene: str, cost: str = "wall_seconds") -> list[dict]:
    """Rows of `scene` that can be compared: finite error, finite positive cost, not the reference."""
    return [r for r in rows if r["scene"] == scene and math.isfinite(r["error"])
            and math.isfinite(r[cost]) and r[cost] > 0 and r["is_reference"] != 1]


def pareto_front(rows: list[dict], cost: str = "wall_seconds") -> list[dict]:
    """The non-dominated rows (see the module docstring), in order of increasing cost."""
    def dominates(q, p):
        return (q[cost] <= p[cost] and q["error"] <= p["error"]
                and (q[cost] < p[cost] or q["error"] < p["error"]))
    front = [p for p in rows if not any(dominates(q, p) for q in rows if q is not p)]
    return sorted(front, key=lambda r: (r[cost], r["error"]))


def cheapest_meeting(rows: list[dict], target: float, cost: str = "wall_seconds") -> dict | None:
    """The least-cost row with error <= target (ties: smaller error), or None."""
    ok = [r for r in rows if r["error"] <= target]
    return min(ok, key=lambda r: (r[cost], r["error"])) if ok else None


def spacing_text(spacing: float) -> str:
    """0.0005 -> '0.5 mm', 4e-05 -> '40 µm'."""
    return f"{spacing * 1e3:g} mm" if spacing >= 1e-4 else f"{spacing * 1e6:g} µm"


def point_label(r: dict, with_cfl: bool = True) -> str:
    recon = "MUSCL" if r["reconstruction"] == "muscl" else "1st order"
    text = f"{spacing_text(r['spacing'])} {recon} {r['jh2_update']}"
    return text + (f" cfl {r['cfl']:g}" if with_cfl else "")


def error_text(value: float, unit: str) -> str:
    scale, shown = UNIT_DISPLAY.get(unit, (1.0, unit))
    return f"{value * scale:.3g} {shown}".strip()


def cost_text(r: dict, cost: str) -> str:
    steps = f"{r['particle_steps']:.3g} particle-steps"
    if cost == "particle_steps":
        return steps
    threads = r.get("threads", math.nan)
    on = f" on {int(threads)} thread{'s' if threads != 1 else ''}" if math.isfinite(threads) else ""
    return f"{r['wall_seconds']:.3g} s wall{on} ({steps})"


def advice_text(rows: list[dict], scene: str, target: float, cost: str = "wall_seconds") -> str:
    cands = candidates(rows, scene, cost)
    unit = cands[0].get("error_unit", "") if cands else ""
    best = cheapest_meeting(cands, target, cost)
    metric = cands[0].get("error_metric", "error") if cands else "error"
    if best is None:
        if not cands:
            return f"{scene}: no usable rows"
        closest = min(cands, key=lambda r: r["error"])
        return (f"{scene}: no grid point has {metric} <= {error_text(target, unit)}; the most accurate is "
                f"{point_label(closest)} with {error_text(closest['error'], unit)}, {cost_text(closest, cost)}")
    return (f"{scene}: for {metric} <= {error_text(target, unit)} use {point_label(best)}: error "
            f"{error_text(best['error'], unit)}, it costs {cost_text(best, cost)} ({int(best['particles'])} "
            f"particles, {int(best['steps'])} steps)")


def _log_ok(values: list[float]) -> bool:
    """Log axis if every value is positive and they span more than a factor 3."""
    return bool(values) and min(values) > 0 and max(values) / min(values) > 3


def plot(rows: list[dict], out: str, cost: str = "wall_seconds") -> None:
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import figure_style as fs

    fs.apply()
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FormatStrFormatter

    names = scenes(rows)
    w = fs.width("double")
    # three panels get narrower titles and more height
    wrap = 52 if len(names) <= 2 else 34
    fig, axes = plt.subplots(1, len(names), figsize=(w, (0.5 if len(names) <= 2 else 0.66) * w), squeeze=False,
                             constrained_layout=True)
    for ax, scene in zip(axes[0], names):
        cands = candidates(rows, scene, cost)
        unit = cands[0].get("error_unit", "") if cands else ""
        scale, shown = UNIT_DISPLAY.get(unit, (1.0, unit))
        for (recon, jh2), (marker, colour, filled) in MARKERS.items():
            pts = [r for r in cands if r["reconstruction"] == recon and r["jh2_update"] == jh2]
            if not pts:
                continue
            ax.scatter([r[cost] for r in pts], [r["error"] * scale for r in pts], marker=marker, s=16,
                       edgecolors=colour, facecolors=colour if filled else "none", linewidths=0.9,
                       label=f"{'MUSCL' if recon == 'muscl' else 'first order'}, {jh2} JH-2", zorder=3)
        front = pareto_front(cands, cost)
        for r in cands:  # the CFL of off-front points at a non-default CFL (front labels say it)
            if abs(r["cfl"] - DEFAULT_CFL) > 1e-12 and not any(r is q for q in front):
                ax.annotate(f"cfl {r['cfl']:g}", (r[cost], r["error"] * scale), textcoords="offset points",
                            xytext=(5, -10), fontsize=fs.FONT_PT - 2.5, color="0.35")
        if front:
            ax.plot([r[cost] for r in front], [r["error"] * scale for r in front], "-", color="k", lw=1.0,
                    alpha=0.7, zorder=2, marker="o", ms=7, mfc="none", mec="0.3",
                    label="Pareto front (ringed)")
            for k, r in enumerate(front):
                # tied points share a position: stack their labels
                ties = sum(1 for q in front[:k] if q[cost] == r[cost] and q["error"] == r["error"])
                ax.annotate(point_label(r, abs(r["cfl"] - DEFAULT_CFL) > 1e-12), (r[cost], r["error"] * scale),
                            textcoords="offset points", xytext=(5, 3 + 7 * ties), fontsize=fs.FONT_PT - 2.5)
        if _log_ok([r[cost] for r in cands]):
            ax.set_xscale("log")
        if _log_ok([r["error"] for r in cands]):
            ax.set_yscale("log")
        # plain numbers, not 4×10^1, on log axes; minor ticks labelled when under a decade shows
        for axis, values in ((ax.xaxis, [r[cost] for r in cands]), (ax.yaxis, [r["error"] * scale for r in cands])):
            axis.set_major_formatter(FormatStrFormatter("%g"))
            # (cost labels like 4e+06 are too wide for the minor ticks of the x axis)
            short = axis is ax.yaxis and _log_ok(values) and max(values) / min(values) < 30
            axis.set_minor_formatter(FormatStrFormatter("%g" if short else ""))
        refs = [r for r in rows if r["scene"] == scene and r["is_reference"] == 1]
        metric = cands[0].get("error_metric", "error") if cands else "error"
        title = f"{scene}: {metric}"
        if refs:
            title += f"\nreference: {point_label(refs[0])} ({cost_text(refs[0], cost)})"
        import textwrap
        ax.set_title("\n".join(textwrap.fill(line, wrap) for line in title.split("\n")), fontsize=fs.FONT_PT - 1)
        ax.set_xlabel(COSTS[cost])
        ax.set_ylabel(f"error ({shown})" if shown else "error")
        ax.grid(True, which="both", alpha=0.3)
        if cands:
            ax.legend(fontsize=fs.FONT_PT - 1.5, loc="best")
        else:
            ax.text(0.5, 0.5, "no usable runs", transform=ax.transAxes, ha="center", va="center", color="0.5")
    fig.savefig(out)
    plt.close(fig)


def parse_advice(text: str) -> tuple[str, float]:
    scene, sep, value = text.partition("=")
    target = _number(value)
    if not sep or not scene or not (target >= 0):
        raise StudyError(f"--advice wants SCENE=TARGET (TARGET a non-negative SI number), not {text!r}")
    return scene, target


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("csv", nargs="?", default="figures/speed_accuracy.csv")
    ap.add_argument("--out", help="PNG (default: the CSV's name with .png)")
    ap.add_argument("--cost", choices=sorted(COSTS), default="wall_seconds")
    ap.add_argument("--advice", action="append", default=[], metavar="SCENE=TARGET",
                    help="print the cheapest grid point with error <= TARGET (SI, the scene's error unit)")
    a = ap.parse_args(argv)
    try:
        rows = read_rows(a.csv)
        advice = [parse_advice(t) for t in a.advice]
    except StudyError as e:
        print(f"speed_accuracy.py: {e}", file=sys.stderr)
        return 1
    for scene in scenes(rows):
        front = pareto_front(candidates(rows, scene, a.cost), a.cost)
        print(f"{scene}: Pareto front ({a.cost}): " + "; ".join(
            f"{point_label(r)} [{error_text(r['error'], r.get('error_unit', ''))}, {r[a.cost]:.3g}]" for r in front))
    for scene, target in advice:
        print(advice_text(rows, scene, target, a.cost))
    out = a.out or os.path.splitext(a.csv)[0] + ".png"
    plot(rows, out, a.cost)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
