"""Failure-front position versus time in a Shard run.

    xvfb-run -a pvpython postprocess/failure_front.py RUN_DIR [--body NAME] [--threshold 0.99]
                         [--out FILE.csv] [--plot FILE.png] [--width single|double|INCHES]
                         [--origin-velocity 0] [--fit SERIES] [--fit-from TIME] [--fit-to TIME]
                         [--fit-across-jumps] [--reference TIME,LENGTH[,LABEL]] [--bands N]

(Also runs under Debian's /usr/bin/python3; it needs numpy, and matplotlib for --plot.)

Definitions, for every frame of RUN_DIR/particles.pvd (time t):

  failed set   the particles of the body (default `target`; the point array "body" indexes
               the [[body]] list of RUN_DIR/case.toml) with D >= threshold (default 0.99).
  distance     s * (x - V t), the signed distance from the initial impact plane x = 0, with
               s = +1 for a body that starts on the +x side of x = 0 (s = -1 on the -x side),
               so the distance grows into the body. V = --origin-velocity (default 0, the
               plane x = 0 fixed in the lab frame); V = 250 m/s measures from the contact
               plane of the 500 m/s glass-rod pair, which moves at 250 m/s.
  front_connected  the headline: the far end of the failed zone attached to the impact face,
               i.e. of the failed particles joined to a failed particle of the body's first
               lattice column (the face at x = 0) through failed particles that were lattice
               neighbours (8-neighbourhood) at t = 0. This is the boundary of the failed
               region the paper's Fig. 6 reports.
  front        the largest distance over the whole failed set: it also counts failure that is
               not attached to the zone, such as a spall at the free rear end or isolated
               failed spots ahead of the zone.
  front_surface  the same as front over the particles that started (t = 0, by "id") in the
               body's outermost lattice row, y = y1 - Δ/2 (in a rod: the free surface).
  front_axis   the same over the innermost row, y = y0 + Δ/2 (in a rod: the axis).
  front_section  where at least half of the body's cross-section has failed, counted from the
               face: the lattice columns (particles that started at one x) are taken in order
               from the face, each with its failed fraction (the failed share of the column's
               volume: weights y at t = 0 in an axisymmetric body, i.e. ring volumes, equal
               weights in a planar one); front_section is the mean distance of the column's
               particles of the last column of the run from the face whose fraction is >= 0.5.
               An integral measure: a one-particle failed layer along the surface or the axis,
               which moves front_connected, moves it only through its share of the section.
  failed_length  the body's failed volume as a length: where a sharp front would stand that
               had the whole cross-section failed behind it, nothing ahead, and the same
               failed volume. With the columns' failed fractions f_c (as for front_section)
               and their current slabs [e_c, e_c+1] (edges halfway between the mean distances
               of neighbouring columns; the first and last slab as wide as their neighbours'
               spacing), failed_length = e_0 + sum_c f_c (e_c+1 - e_c): the face's distance
               plus the failed length of the body. It counts all failed material, the zone,
               the spots ahead of it and a rear spall, each by its share of the section.
  Layers and neighbours are Lagrangian (shard_run.Layers): a surface particle stays in the
  surface layer however far it moves. A frame with no failed particle in a set gives NaN.

  jump         a series advances by more than 1.5 c_L Δt + 2 Δ between two frames, faster
               than a stress wave could carry failure: the failure nucleated ahead of the
               front (c_L, the body's longitudinal wave speed, from its material in the case
               as run; without it, a jump is an advance over five times the median advance).

Writes CSV columns time, front, front_surface, front_axis, front_connected (SI: s, m) to --out
(default RUN_DIR/failure_front.csv). Prints, at the last frame, the attached zone first, then
`front` and how far it lies beyond the zone; the mean speed of the attached zone
front_connected(t_last)/t_last; and the least-squares slope of the --fit series (default
front_connected) over --fit-from <= t <= --fit-to (default: from the first frame with a front),
stopping at the frame before its first jump unless --fit-across-jumps. --plot draws the curves
in mm vs µs, the fit and the jumps; --reference adds a marked point, e.g.
--reference "20us,28mm,paper Fig. 6". --bands N also prints, at the last frame, the far end of
the attached zone in N bands of the body's initial lattice rows (in a rod: N bands of radius,
the axis first), which shows where across the body the headline front_connected comes from.

Exit status: 0 done; 1 bad run directory or arguments.
"""

from __future__ import annotations

import argparse
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # figure_style, shard_run
import numpy as np  # noqa: E402

import figure_style as fs  # noqa: E402
import shard_run  # noqa: E402

COLUMNS = ["time", "front", "front_surface", "front_axis", "front_connected", "front_section", "failed_length"]
_LENGTH = {"m": 1.0, "cm": 1e-2, "mm": 1e-3, "um": 1e-6, "µm": 1e-6}


def parse_length(text: str) -> float:
    m = re.fullmatch(r"\s*([-+0-9.eE]+)\s*([a-zµ]*)\s*", text)
    if not m or (m.group(2) or "m") not in _LENGTH:
        raise ValueError(f"not a length: {text!r} (use m, cm, mm, um)")
    return float(m.group(1)) * _LENGTH[m.group(2) or "m"]


def _max_or_nan(a: np.ndarray) -> float:
    return float(a.max()) if a.size else math.nan


def attached_to_face(failed_cells: np.ndarray) -> np.ndarray:
    """Boolean (n_cols, n_rows) mask of the failed cells 8-connected to a failed cell of
    column 0 through failed cells."""
    if not failed_cells[0].any():
        return np.zeros_like(failed_cells)
    try:
        from scipy import ndimage
    except ImportError:  # plain numpy: grow from column 0 until nothing changes
        reach = np.zeros_like(failed_cells)
        reach[0] = failed_cells[0]
        while True:
            g = reach.copy()
            g[1:] |= reach[:-1]
            g[:-1] |= reach[1:]
            h = g.copy()
            h[:, 1:] |= g[:, :-1]
            h[:, :-1] |= g[:, 1:]
            h &= failed_cells
            if np.array_equal(h, reach):
                return reach
            reach = h
    labels, _ = ndimage.label(failed_cells, structure=np.ones((3, 3), dtype=bool))
    keep = np.unique(labels[0][labels[0] > 0])
    return np.isin(labels, keep)


def attached_particles(layers, failed_ids: np.ndarray) -> np.ndarray:
    """Which of the failed particles (their ids) belong to the zone attached to the face."""
    pos, found = layers.index_of(failed_ids)
    cells = np.zeros((layers.n_cols, layers.n_rows), dtype=bool)
    cells[layers.cols[pos[found]], layers.rows[pos[found]]] = True
    attached = attached_to_face(cells)
    conn = np.zeros(len(pos), dtype=bool)
    conn[found] = attached[layers.cols[pos[found]], layers.rows[pos[found]]]
    return conn


def attached_by_band(run: shard_run.Run, frame: int, bands: int, body: str = "target",
                     threshold: float = 0.99, origin_velocity: float = 0.0) -> list[tuple[int, int, float]]:
    """The attached zone's far end in `bands` bands of the body's initial lattice rows (in a
    rod: of the radius, the axis first), at frame `frame`: [(first_row, last_row, distance)],
    distance NaN where the zone does not reach the band. Rows are Lagrangian, as for
    front_surface and front_axis."""
    b = run.body_index(body)
    layers = run.layers(body)
    if not 1 <= bands <= layers.n_rows:
        raise ValueError(f"--bands {bands}: the body has {layers.n_rows} lattice rows")
    f = run.frame(frame)
    failed = (f.arrays["body"] == b) & (f.arrays["D"] >= threshold)
    dist = layers.sign * (f.points[failed, 0] - origin_velocity * f.time)
    ids = f.arrays["id"][failed]
    conn = attached_particles(layers, ids)
    row = layers.row_of(ids)
    edges = [round(k * layers.n_rows / bands) for k in range(bands + 1)]
    return [(lo, hi - 1, _max_or_nan(dist[conn & (row >= lo) & (row < hi)])) for lo, hi in zip(edges, edges[1:])]


def section_profile(f, sel: np.ndarray, threshold: float, layers, weight_y: bool,
                    origin_velocity: float) -> tuple[np.ndarray, np.ndarray]:
    """(distance, fraction) of the lattice columns of one frame that have particles, face
    first: each column's mean distance and its failed fraction (the failed share of its volume
    at t = 0: weights y in an axisymmetric body, equal in a planar one). `sel` marks the body's
    particles."""
    pos, found = layers.index_of(f.arrays["id"][sel])
    col = layers.cols[pos[found]]
    rows = layers.rows[pos[found]]
    w = (layers.y0 / layers.spacing + rows + 0.5) if weight_y else np.ones(rows.size)  # ∝ y at t = 0
    failed = f.arrays["D"][sel][found] >= threshold
    total = np.bincount(col, weights=w, minlength=layers.n_cols)
    frac = np.bincount(col, weights=w * failed, minlength=layers.n_cols) / np.where(total > 0, total, 1.0)
    dist = layers.sign * (f.points[sel][found][:, 0] - origin_velocity * f.time)
    count = np.bincount(col, minlength=layers.n_cols)
    present = count > 0
    return np.bincount(col, weights=dist, minlength=layers.n_cols)[present] / count[present], frac[present]


def section_fronts(f, sel: np.ndarray, threshold: float, layers, weight_y: bool,
                   origin_velocity: float) -> tuple[float, float]:
    """(front_section, failed_length) of one frame (module docstring)."""
    dist, frac = section_profile(f, sel, threshold, layers, weight_y, origin_velocity)
    if not frac.any():
        return math.nan, math.nan
    failed_length = math.nan
    if dist.size >= 2:
        edges = np.concatenate([[1.5 * dist[0] - 0.5 * dist[1]], 0.5 * (dist[1:] + dist[:-1]),
                                [1.5 * dist[-1] - 0.5 * dist[-2]]])
        failed_length = float(edges[0] + np.sum(frac * np.diff(edges)))
    below = np.flatnonzero(frac < 0.5)
    last = (below[0] if below.size else frac.size) - 1
    return (float(dist[last]) if last >= 0 else math.nan), failed_length


def front_series(run: shard_run.Run, body: str = "target", threshold: float = 0.99,
                 origin_velocity: float = 0.0) -> dict:
    """{column: array over frames} with the columns of COLUMNS (see the module docstring)."""
    b = run.body_index(body)
    layers = run.layers(body)
    weight_y = run.geometry == "axisymmetric"
    rows = {c: [] for c in COLUMNS}
    for i in range(len(run.frames)):
        f = run.frame(i)
        for a in ("D", "body", "id"):
            if a not in f.arrays:
                raise shard_run.RunError(f"{f.path} has no point array {a!r}")
        sel = f.arrays["body"] == b
        failed = sel & (f.arrays["D"] >= threshold)
        dist = layers.sign * (f.points[failed, 0] - origin_velocity * f.time)
        row = layers.row_of(f.arrays["id"][failed])
        rows["time"].append(f.time)
        rows["front"].append(_max_or_nan(dist))
        rows["front_surface"].append(_max_or_nan(dist[row == layers.n_rows - 1]))
        rows["front_axis"].append(_max_or_nan(dist[row == 0]))
        conn = attached_particles(layers, f.arrays["id"][failed])
        rows["front_connected"].append(_max_or_nan(dist[conn]))
        section, failed_length = section_fronts(f, sel, threshold, layers, weight_y, origin_velocity)
        rows["front_section"].append(section)
        rows["failed_length"].append(failed_length)
    return {k: np.array(v, dtype=float) for k, v in rows.items()}


SERIES = {"connected": "front_connected", "front": "front", "surface": "front_surface", "axis": "front_axis",
          "failed": "failed_length"}
JUMP_SPEED_FACTOR = 1.5  # × c_L: no stress wave carries failure faster
JUMP_SLACK_SPACINGS = 2  # the lattice moves a front in steps of Δ


def longitudinal_speed(run: shard_run.Run, body: str) -> float:
    """c_L = sqrt((K + 4G/3) / rho0) of the body's material in the case as run (NaN if the
    case does not list it): K = K1 (jh2_polynomial), K (linear), rho0 c0^2 (mie_gruneisen)."""
    try:
        case = run.case()
        name = case["body"][run.body_index(body)]["material"]
        m = next(x for x in case.get("material", []) if x.get("name") == name)
        rho0 = float(m["rho0"])
        K = {"jh2_polynomial": lambda: float(m["K1"]), "linear": lambda: float(m["K"]),
             "mie_gruneisen": lambda: rho0 * float(m["c0"]) ** 2}[m["eos"]]()
        return math.sqrt((K + 4.0 / 3.0 * float(m.get("G", 0.0))) / rho0)
    except (KeyError, StopIteration, TypeError, ValueError, shard_run.RunError):
        return math.nan


def first_jump(t: np.ndarray, x: np.ndarray, c_L: float, spacing: float) -> int | None:
    """Index i of the first frame that x reaches by a jump from frame i-1 (see the module
    docstring), or None."""
    ok = np.flatnonzero(np.isfinite(x))
    if ok.size < 2:
        return None
    dt, dx = np.diff(t[ok]), np.diff(x[ok])
    if math.isfinite(c_L):
        limit = JUMP_SPEED_FACTOR * c_L * dt + JUMP_SLACK_SPACINGS * spacing
    else:
        positive = dx[dx > 0]
        limit = np.full_like(dx, 5 * float(np.median(positive)) if positive.size else np.inf)
    k = np.flatnonzero(dx > limit)
    return int(ok[k[0] + 1]) if k.size else None


def growth_end(x: np.ndarray, spacing: float) -> int | None:
    """Index of the last frame of the first growth phase: the frame after which x advances by
    less than 2 Δ (it stalls), or None if it never does."""
    ok = np.flatnonzero(np.isfinite(x))
    for a, b in zip(ok[:-1], ok[1:]):
        if x[b] - x[a] < JUMP_SLACK_SPACINGS * spacing:
            return int(a)
    return None


def fit_mask(series: dict, column: str = "front_connected", fit_from: float | None = None,
             fit_to: float | None = None, stop: int | None = None) -> np.ndarray:
    """Frames fitted: a value in `column`, within [fit_from, fit_to], before frame `stop`."""
    t, x = series["time"], series[column]
    use = np.isfinite(x)
    if fit_from is not None:
        use &= t >= fit_from * (1 - 1e-9)
    if fit_to is not None:
        use &= t <= fit_to * (1 + 1e-9)
    if stop is not None:
        use &= np.arange(t.size) < stop
    return use


def front_speed(series: dict, column: str = "front_connected", fit_from: float | None = None,
                fit_to: float | None = None, stop: int | None = None) -> tuple:
    """(slope m/s, first and last time fitted s, frames used): least squares of
    series[column](t) over the frames of fit_mask."""
    use = fit_mask(series, column, fit_from, fit_to, stop)
    t = series["time"][use]
    if use.sum() < 2:
        return math.nan, math.nan, math.nan, int(use.sum())
    slope = np.polyfit(t, series[column][use], 1)[0]
    return float(slope), float(t.min()), float(t.max()), int(use.sum())


def write_csv(path: str, series: dict) -> None:
    with open(path, "w") as f:
        f.write(",".join(COLUMNS) + "\n")
        for i in range(len(series["time"])):
            f.write(",".join(repr(float(series[c][i])) for c in COLUMNS) + "\n")


def parse_reference(text: str) -> tuple[float, float, str]:
    """--reference TIME,LENGTH[,LABEL] -> (s, m, label)."""
    parts = [p.strip() for p in text.split(",")]
    if len(parts) < 2:
        raise ValueError("--reference needs TIME,LENGTH[,LABEL]")
    return shard_run.parse_time(parts[0]), parse_length(parts[1]), ",".join(parts[2:]) or "reference"


def time_axes(ax, reference=None) -> None:
    """A distance-against-time panel: the --reference point (if any), labels, limits, grid."""
    if reference is not None:
        rt, rx, label = reference
        ax.plot([rt * 1e6], [rx * 1e3], "k*", ms=8, label=label)
    ax.set_xlabel("time (µs)")
    ax.set_ylabel("distance from the impact plane (mm)")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.grid(True, alpha=0.3)


def plot(path: str, series: dict, title: str, fit: dict, jumps: dict, reference=None, width="single") -> None:
    fs.apply()
    import matplotlib.pyplot as plt

    t = series["time"] * 1e6
    w = fs.width(width)
    fig, ax = plt.subplots(figsize=(w, 0.62 * w + 0.9))
    ax.plot(t, series["front_connected"] * 1e3, "o-", color="C0", lw=1.6, ms=3,
            label="attached failed zone (front_connected)")
    ax.plot(t, series["front"] * 1e3, "--", color="0.35", lw=0.9, label="farthest failed particle (front)")
    ax.plot(t, series["front_surface"] * 1e3, ":", color="C1", lw=0.9, label="surface layer")
    ax.plot(t, series["front_axis"] * 1e3, "-.", color="C2", lw=0.9, label="axis layer")
    ax.plot(t, series["failed_length"] * 1e3, "s-", color="C4", lw=1.2, ms=2.5,
            label="failed volume as a length (failed_length)")
    if math.isfinite(fit["slope"]):
        use = fit["mask"]
        c = np.polyfit(series["time"][use], series[fit["column"]][use], 1)
        tt = np.array([fit["t0"], fit["t1"]])
        ax.plot(tt * 1e6, np.polyval(c, tt) * 1e3, "-", color="C3", lw=2.2, alpha=0.5,
                label=f"fit {fit['t0'] * 1e6:.3g}–{fit['t1'] * 1e6:.3g} µs: {fit['slope'] * 1e-3:.2f} mm/µs")
    for i, (col, k) in enumerate(sorted(jumps.items(), key=lambda kv: kv[1])):
        ax.plot([t[k]], [series[col][k] * 1e3], "v", color="C3", ms=5,
                label="jump: failure ahead of the front" if i == 0 else None)
    time_axes(ax, reference)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=2, fontsize=fs.FONT_PT - 1.5)
    if title:
        ax.set_title(title)
    fig.savefig(path)
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    ap.add_argument("--body", default="target", help="body to track (default: target)")
    ap.add_argument("--threshold", type=float, default=0.99, help="D at or above which a particle is failed")
    ap.add_argument("--out", help="CSV file (default: RUN_DIR/failure_front.csv)")
    ap.add_argument("--plot", help="PNG of the front versus time")
    ap.add_argument("--origin-velocity", type=float, default=0.0,
                    help="measure from the plane x = V t moving at V m/s (default 0: the plane x = 0)")
    ap.add_argument("--fit", default="connected", choices=sorted(SERIES),
                    help="series whose speed is fitted (default connected: the attached zone)")
    ap.add_argument("--fit-from", help="fit over t >= this time (default: the first frame with a front)")
    ap.add_argument("--fit-to", help="fit over t <= this time (default: the frame before the first jump)")
    ap.add_argument("--fit-across-jumps", action="store_true", help="do not stop the fit at a jump")
    ap.add_argument("--width", default="single", help="--plot width: single (3.5 in, default), double or inches")
    ap.add_argument("--title", help="--plot heading (default: body, threshold, spacing)")
    ap.add_argument("--reference", help="a point to mark on --plot: TIME,LENGTH[,LABEL], e.g. '20us,28mm,paper'")
    ap.add_argument("--bands", type=int, default=0,
                    help="also print the attached zone's far end in this many bands of the initial lattice rows "
                         "(in a rod: of the radius, the axis first) at the last frame")
    args = ap.parse_args(argv)

    try:
        reference = parse_reference(args.reference) if args.reference else None
        fit_from = shard_run.parse_time(args.fit_from) if args.fit_from else None
        fit_to = shard_run.parse_time(args.fit_to) if args.fit_to else None
        if not 0 < args.threshold <= 1:
            raise ValueError(f"--threshold {args.threshold} is not in (0, 1]")
        run = shard_run.Run(args.run_dir)
        series = front_series(run, args.body, args.threshold, args.origin_velocity)
    except (shard_run.RunError, ValueError) as e:
        print(f"failure_front: {e}", file=sys.stderr)
        return 1
    if series["time"].size == 0:
        print(f"failure_front: {run.pvd} lists no frames", file=sys.stderr)
        return 1

    out = args.out or os.path.join(run.dir, "failure_front.csv")
    write_csv(out, series)
    c_L = longitudinal_speed(run, args.body)
    try:
        spacing = run.spacing
    except shard_run.RunError:
        spacing = 0.0
    jumps = {c: k for c in COLUMNS[1:] if (k := first_jump(series["time"], series[c], c_L, spacing)) is not None}
    column = SERIES[args.fit]
    # The default window is the series' first growth phase: it stops short of a jump (an
    # advance no wave could make) and where the series stalls (the zone stops growing).
    stop = None if args.fit_across_jumps else jumps.get(column)
    stalled = growth_end(series[column], spacing) if fit_to is None else None
    stop_why = "its jump" if stop is not None else ""
    if stalled is not None and (stop is None or stalled + 1 < stop):
        stop, stop_why = stalled + 1, "it stops growing"
    slope, t0, t1, n = front_speed(series, column, fit_from, fit_to, stop)

    def mm(v):
        return "none" if not math.isfinite(v) else f"{v * 1e3:.3f} mm"

    t = series["time"][-1]
    origin = "x = 0" if args.origin_velocity == 0 else f"x = {args.origin_velocity:g} m/s * t"
    conn, far = series["front_connected"][-1], series["front"][-1]
    print(f"attached failed zone of body {args.body!r} (D >= {args.threshold:g}, front_connected) at t = "
          f"{shard_run.format_time(t)}: {mm(conn)} from {origin}")
    beyond = far - conn if math.isfinite(far) and math.isfinite(conn) else math.nan
    print(f"farthest failed particle (front): {mm(far)}"
          + (f", {beyond * 1e3:.3f} mm beyond the attached zone: failure detached from it"
             if math.isfinite(beyond) and beyond > 2 * spacing else ""))
    print(f"surface layer {mm(series['front_surface'][-1])}, axis layer {mm(series['front_axis'][-1])}")
    print(f"half the cross-section failed (front_section) to {mm(series['front_section'][-1])}; "
          f"failed volume as a length of the whole section (failed_length): {mm(series['failed_length'][-1])}")
    if args.bands:
        try:
            by_band = attached_by_band(run, len(series["time"]) - 1, args.bands, args.body, args.threshold,
                                       args.origin_velocity)
        except (shard_run.RunError, ValueError) as e:
            print(f"failure_front: {e}", file=sys.stderr)
            return 1
        print(f"attached zone by band of the {by_band[-1][1] + 1} lattice rows (axis first): " + "; ".join(
            f"rows {lo}-{hi} {mm(d)}" for lo, hi, d in by_band))
    if t > 0 and math.isfinite(conn):
        print(f"mean speed of the attached zone front_connected(t)/t: {conn / t * 1e-3:.3f} mm/us")
    for c, k in sorted(jumps.items(), key=lambda kv: kv[1]):
        print(f"jump: {c} goes from {mm(series[c][k - 1]) if k else 'none'} to {mm(series[c][k])} between "
              f"{shard_run.format_time(series['time'][k - 1])} and {shard_run.format_time(series['time'][k])}"
              + (f" (faster than {JUMP_SPEED_FACTOR:g} c_L = {JUMP_SPEED_FACTOR * c_L * 1e-3:.2f} mm/us)"
                 if math.isfinite(c_L) else ""))
    if math.isfinite(slope):
        print(f"speed of {column} (least squares over {n} frames, {shard_run.format_time(t0)} to "
              f"{shard_run.format_time(t1)}{', up to where ' + stop_why if stop is not None else ''}): "
              f"{slope * 1e-3:.3f} mm/us")
    print(f"wrote {out}")
    if args.plot:
        title = args.title if args.title is not None else \
            f"failure front of '{args.body}', D ≥ {args.threshold:g}, Δ = {spacing * 1e3:g} mm"
        fit = {"slope": slope, "t0": t0, "t1": t1, "column": column,
               "mask": fit_mask(series, column, fit_from, fit_to, stop)}
        plot(args.plot, series, title, fit, jumps, reference, args.width)
        print(f"wrote {args.plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
