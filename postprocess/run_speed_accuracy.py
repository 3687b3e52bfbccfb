"""The speed–accuracy study (docs/speed-accuracy.md): run a grid of numerical choices, measure cost and error.

    /usr/bin/python3 postprocess/run_speed_accuracy.py [--grid quick|full]
        [--scenes glass,glass_regularised,bc4] [--rate-limit 0.5]
        [--runs-dir runs/speed_accuracy] [--threads 1] [--shard build/solver/app/shard]
        [--out figures/speed_accuracy.csv] [--plot FILE.png] [--reference-glass DIR]
        [--reference-glass-regularised DIR] [--reference-bc4 DIR] [--front-command "xvfb-run -a pvpython"]
        [--glass-metric failed_length|front_connected] [--rerun-failed] [--dry-run]
        [--advice SCENE=TARGET ...]

For each scene it runs `shard run CASE --out RUNS_DIR/SCENE/NAME --threads T --quiet --set ...`
over a grid of
    scene.spacing × numerics.reconstruction (first_order | muscl)
                  × numerics.jh2_update (explicit | iterative) × numerics.cfl
(the case-file keys of interface.md, as solver/shard/scene/case_parser.cpp reads them), skips a
run whose directory already holds a summary.json with status "completed" (or "failed", unless
--rerun-failed: a numerical failure repeats deterministically), so an interrupted study resumes
where it stopped, and writes one CSV row per run (columns below) to --out, then the figure
(postprocess/speed_accuracy.py) to --plot (default: --out with .png). Rows of scenes not run
this time are kept from an existing --out, so one scene can be re-run alone. Runs are made
cheapest first; nothing runs in parallel (use --threads for the solver's own threads).

Cost: wall_seconds and particles × steps from the run's summary.json. Error: against the
reference run — by default the grid's designated finest point (GRIDS below), or a run made
elsewhere (--reference-glass / --reference-glass-regularised / --reference-bc4 DIR; it must
be the same scene with the same coarsening; it is listed in the CSV with is_reference = 1).

Scenes and error metrics:
  glass   the half model cases/glass_rod_pair_half.toml for every run (the pair in its
          centre-of-mass frame: half the particles, the same front; README "Glass rods"). The
          metric (--glass-metric) is, at the frame at t = 20 µs, computed by
          postprocess/failure_front.py run under --front-command, either
            failed_length (default)  the failed volume as the length of a wholly failed rod:
                          the measure that comes closest to converging with the spacing
                          (README "What converges": to 12 µs it does, at 20 µs the finest
                          runs spread over 2.4 mm);
            front_connected  the far end of the failed zone attached to the face, which does
                          not converge (it grows as the spacing shrinks): an error against
                          the reference run, not against the answer.
          error = |metric − metric_ref| (m). The CSV has both, in the lab frame of the pair
          (half-model value + 250 m/s × 20 µs = +5 mm, as the README's tables); the shift
          cancels in the error. A run without any failure counts as 0 (the contact plane) in
          both. The full grid's reference is Δ = 0.05 mm MUSCL/explicit (200 000 particles, the
          finest run of the convergence table). Output: frames every 5 µs only (the metric
          needs t = 0 and t = 20 µs).
  glass_regularised  the same runs and metric with the regularised glass: a case-local
          material (run_front_convergence.case_text, written to
          RUNS_DIR/glass_regularised/case.toml) with damage_rate_limit = --rate-limit (1/µs,
          default 0.5: the calibration of README "What converges") and bulking_in_tension =
          true. Its failed length converges with the spacing and hardly depends on the CFL
          number, so its errors are against the answer. Explicit JH-2 only (shard refuses
          bulking_in_tension with the iterative update); the grid adds 0.1 mm, its default
          reference is the 0.1 mm MUSCL/explicit point, and a finer run is passed with
          --reference-glass-regularised (the README's: run_front_convergence.py --rates 0.5
          --bulking-in-tension --spacings 0.04).
  bc4     cases/bc4.toml coarsened like tests/scenes/CMakeLists.txt does, with a longer record
          (2.5 µs) and an 8 mm LiF window (instead of 24.84 mm; arithmetic at BC4_WINDOW). The
          strip is two rows wide at every spacing (see bc4_strip_rows; the case has five):
          — 80 µm at 40 µm, 40 µm at 20 µm, 20 µm at 10 µm; probes on the lower row.
          error = the L1 (time-mean) |vx − vx_ref| of probe A over the common record,
          the run interpolated onto the reference's sample times (plate_velocity.py's
          history_difference), m/s. Also precursor_error = amplitude/amplitude_ref − 1 with the
          precursor amplitude defined as tests/scenes/check_plate_precursor.py defines it
          (plate_velocity.precursor with the impedance-match level of impedance_match.estimate
          ("bc4") as detection threshold — the same calls), and every run is passed through
          check_plate_precursor.main with unlimited tolerances, which checks that the run is
          the BC4 shot and that the record ends before the window's rear can signal back (a
          failure goes to the notes). Flyer 4.84 mm and target 10.32 mm must be whole numbers
          of cells, so the spacing must divide 40 µm (80 µm does not: 60.5 flyer cells).
          Output: first and last frames only.

CSV columns: scene, spacing (m), reconstruction, jh2_update, cfl, particles, steps,
particle_steps, wall_seconds, threads, error, error_metric, error_unit, is_reference,
front_connected (glass scenes, m, lab frame), precursor_amplitude (bc4, m/s), precursor_error (bc4,
relative), max_velocity_error (bc4, m/s), status, run_dir, notes, failed_length (glass scenes, m,
lab frame).

Plain /usr/bin/python3 with numpy (matplotlib for the figure); the glass metric needs
ParaView's pvpython and xvfb-run (failure_front.py also runs under /usr/bin/python3 if
ParaView's vtkmodules are importable: --front-command /usr/bin/python3).
Exit status 0 (even if some runs failed numerically: they are rows with status failed);
1 for bad arguments, a missing shard binary or a failed post-processing step; 2 if shard
rejects its input (a grid bug).
"""

from __future__ import annotations

import argparse
import contextlib
import csv
import io
import json
import math
import os
import shlex
import subprocess
import sys
import time
from dataclasses import dataclass

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(ROOT, "tests", "scenes"))

import run_front_convergence  # noqa: E402
import speed_accuracy  # noqa: E402

DEFAULT_CFL = 0.3
COLUMNS = ["scene", "spacing", "reconstruction", "jh2_update", "cfl", "particles", "steps", "particle_steps",
           "wall_seconds", "threads", "error", "error_metric", "error_unit", "is_reference", "front_connected",
           "precursor_amplitude", "precursor_error", "max_velocity_error", "status", "run_dir", "notes",
           "failed_length"]
GLASS_METRICS = ("failed_length", "front_connected")
GLASS_SCENES = ("glass", "glass_regularised")  # the same half-model runs, the second regularised
DEFAULT_RATE_LIMIT = 0.5      # 1/µs: the glass calibration of README "What converges"

# --- the scenes ---------------------------------------------------------------------------

GLASS_CASE = os.path.join(ROOT, "cases", "glass_rod_pair_half.toml")
GLASS_TIME = 20e-6            # the front is read at this time (the paper's Fig. 6)
GLASS_COM_SPEED = 250.0       # m/s: half-model frame -> lab frame of the pair
GLASS_ROD = (100e-3, 5e-3)    # rod length and radius: whole numbers of cells

BC4_CASE = os.path.join(ROOT, "cases", "bc4.toml")
BC4_FLYER, BC4_TARGET = 4.84e-3, 10.32e-3
# The LiF window is cut from 24.84 mm to BC4_WINDOW, which is safe while no signal from its
# rear free surface can reach A before the record ends (impedance_match.py's return_t):
#   t_return = L_t / c_L,B4C + L_w / c_L,LiF + L_w / C_back,LiF
#            = 0.734 µs + L_w (1/7.16 + 1/9.67) µs/mm = 0.734 µs + 0.2431 µs/mm × L_w,
# so a 2.5 µs record needs L_w >= (2.5 − 0.734) / 0.2431 = 7.27 mm; 8 mm gives t_return =
# 2.68 µs (0.18 µs of margin) and is a whole number of cells at every spacing dividing 40 µm.
# (tests/scenes uses 4 mm for its 1.5 µs record: t_return = 1.71 µs.) Checked again at start
# (check_bc4_window) and per run (check_plate_precursor).
BC4_WINDOW = 8e-3
BC4_STRIP = 50e-6             # the case's strip width; coarse runs use the nearest whole rows


@dataclass(frozen=True)
class Point:
    """One grid point: the numerical choices of one run."""
    scene: str
    spacing: float            # m
    reconstruction: str       # first_order | muscl
    jh2_update: str           # explicit | iterative
    cfl: float = DEFAULT_CFL

    @property
    def name(self) -> str:
        d = f"{self.spacing * 1e3:g}mm" if self.scene in GLASS_SCENES else f"{self.spacing * 1e6:g}um"
        return f"d{d}_{self.reconstruction}_{self.jh2_update}_cfl{self.cfl:g}"


def _um(x: float) -> str:
    return f'"{x * 1e6:.10g} um"'


def _mm(x: float) -> str:
    return f'"{x * 1e3:.10g} mm"'


def _whole_cells(length: float, spacing: float) -> bool:
    n = length / spacing
    return abs(n - round(n)) < 1e-6 * max(1.0, n)


BC4_ROWS = 2


def bc4_strip_rows(spacing: float) -> int:
    """Rows of the 1D-strain strip: two at every spacing, so the study varies only the grid's
    settings. The row count is itself a setting that matters with the explicit JH-2 update:
    in a 5-row strip the damage localises across the rows (README "B4C plate impact"),
    which would dominate every error against a 5-row reference."""
    return BC4_ROWS


def scene_overrides(p: Point, end_time: float) -> tuple[str, list[str], str]:
    """(case file, --set overrides, CSV notes) of a grid point."""
    glass = p.scene in GLASS_SCENES
    sets = [f"scene.spacing={_mm(p.spacing) if glass else _um(p.spacing)}",
            f"numerics.reconstruction={p.reconstruction}", f"numerics.jh2_update={p.jh2_update}",
            f"numerics.cfl={p.cfl:g}", f'scene.end_time="{end_time * 1e6:g} us"']
    if glass:
        for length in GLASS_ROD:
            if not _whole_cells(length, p.spacing):
                raise ValueError(f"glass spacing {p.spacing} m: the rod ({GLASS_ROD} m) is not whole cells")
        sets += ['output.interval="5 us"']
        notes = ("half model cases/glass_rod_pair_half.toml; failed_length and front_connected at 20 us, "
                 "lab frame (half + 5 mm); frames every 5 us")
        return GLASS_CASE, sets, notes
    for length in (BC4_FLYER, BC4_TARGET, BC4_WINDOW):
        if not _whole_cells(length, p.spacing):
            raise ValueError(f"bc4 spacing {p.spacing} m: {length} m is not a whole number of cells")
    rows = bc4_strip_rows(p.spacing)
    width = rows * p.spacing
    y = f'["0 um",{_um(width)}]'
    sets += [f"body.flyer.y={y}", f"body.target.y={y}", f"body.window.y={y}",
             f'wall[1].point=["0 um",{_um(width)}]',
             f'body.window.x=["10.32 mm",{_mm(BC4_TARGET + BC4_WINDOW)}]', "output.interval=0"]
    # Probes on the strip's lower row (the case puts them at y = 25 µm, outside a 2-row strip
    # at 10 µm); in 1D strain every row is alike.
    yp = _um(0.5 * p.spacing)
    sets += [f'probe.A.at=["10.315 mm",{yp}]', f'probe.A_lif.at=["10.325 mm",{yp}]',
             f'probe.mid.at=["5.165 mm",{yp}]']
    notes = (f"strip {width * 1e6:g} um ({rows} rows); LiF window {BC4_WINDOW * 1e3:g} mm; "
             f"record {end_time * 1e6:g} us; probe A")
    return BC4_CASE, sets, notes


# --- the grids ------------------------------------------------------------------------------

@dataclass(frozen=True)
class SceneGrid:
    spacings: tuple[float, ...]           # every reconstruction × jh2_update at the default CFL
    cfl_spacing: float | None             # extra CFL points (MUSCL, explicit) at this spacing
    cfls: tuple[float, ...]
    reference: Point                      # the default reference (also run)
    end_time: float                       # s
    jh2_updates: tuple[str, ...] = ("explicit", "iterative")


# Spacings are whole cells of the bodies: the glass rod's 5 mm radius rules out the 0.8 and
# 0.4 mm of the issue (6.25 and 12.5 rows; the lattice rounds the body to 4.8 or 5.2 mm), so
# the glass grid halves from 1 mm; BC4's flyer rules out 80 µm (see the module docstring).
GRIDS = {
    "full": {
        "glass": SceneGrid((1.0e-3, 0.5e-3, 0.25e-3, 0.2e-3), 0.5e-3, (0.15, 0.5),
                           Point("glass", 0.05e-3, "muscl", "explicit"), GLASS_TIME),
        # its failed length converges, so the grid goes a spacing finer (0.1 mm); the default
        # reference is that spacing's MUSCL/explicit point, a finer run is --reference-glass-regularised
        "glass_regularised": SceneGrid((1.0e-3, 0.5e-3, 0.25e-3, 0.2e-3, 0.1e-3), 0.5e-3, (0.15, 0.5),
                                        Point("glass_regularised", 0.1e-3, "muscl", "explicit"), GLASS_TIME,
                                        ("explicit",)),
        "bc4": SceneGrid((40e-6, 20e-6), 40e-6, (0.15, 0.5),
                         Point("bc4", 10e-6, "muscl", "explicit"), 2.5e-6),
    },
    # Smoke grid: one coarse spacing per scene, the reference being its MUSCL/explicit point,
    # and a short BC4 record (the precursor plateau ends by ~1.0 µs). A minute or two of CPU.
    "quick": {
        "glass": SceneGrid((1.0e-3,), 1.0e-3, (0.5,), Point("glass", 1.0e-3, "muscl", "explicit"), GLASS_TIME),
        "glass_regularised": SceneGrid((1.0e-3,), None, (), Point("glass_regularised", 1.0e-3, "muscl", "explicit"),
                                        GLASS_TIME, ("explicit",)),
        "bc4": SceneGrid((40e-6,), None, (), Point("bc4", 40e-6, "muscl", "explicit"), 1.2e-6),
    },
}


def grid_points(g: SceneGrid, scene: str) -> list[Point]:
    pts = [Point(scene, d, r, j) for d in g.spacings for r in ("first_order", "muscl")
           for j in g.jh2_updates]
    if g.cfl_spacing is not None:
        pts += [Point(scene, g.cfl_spacing, "muscl", "explicit", c) for c in g.cfls]
    pts.append(g.reference)
    return sorted(dict.fromkeys(pts), key=lambda p: (-p.spacing, p.cfl == DEFAULT_CFL, -p.cfl, p.name))


def check_bc4_window(end_time: float) -> None:
    import impedance_match as im
    est = im.estimate_scene("b4c", im.CASES["bc4"][1], BC4_FLYER, BC4_TARGET, BC4_WINDOW, im.load_library())
    if not est.return_t > end_time:
        raise ValueError(f"the {BC4_WINDOW * 1e3:g} mm window lets the rear signal back at "
                         f"{est.return_t * 1e6:.3f} us, before the record ends at {end_time * 1e6:g} us")


# --- running ------------------------------------------------------------------------------

def read_summary(run_dir: str) -> dict | None:
    try:
        with open(os.path.join(run_dir, "summary.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def run_point(shard: str, case: str, sets: list[str], run_dir: str, threads: int, rerun_failed: bool,
              dry_run: bool) -> dict | None:
    """Make the run unless its directory already holds a finished one; its summary.json."""
    s = read_summary(run_dir)
    if s and (s.get("status") == "completed" or (s.get("status") == "failed" and not rerun_failed)):
        print(f"  {run_dir}: {s.get('status')} already, skipped", flush=True)
        return s
    # --force: a failed or interrupted run of this point is replaced (shard run refuses otherwise)
    cmd = [shard, "run", case, "--out", run_dir, "--threads", str(threads), "--quiet", "--force"]
    for x in sets:
        cmd += ["--set", x]
    print("  " + " ".join(shlex.quote(c) for c in cmd), flush=True)
    if dry_run:
        return None
    env = dict(os.environ)
    env.setdefault("OMP_WAIT_POLICY", "passive")  # spinning OpenMP threads crawl on a shared machine
    t0 = time.monotonic()
    rc = subprocess.run(cmd, env=env).returncode
    if rc == 2:
        raise SystemExit(2)  # shard rejected the grid's input: a bug here, not a result
    s = read_summary(run_dir)
    print(f"  -> exit {rc}, {time.monotonic() - t0:.0f} s, status {s.get('status') if s else 'no summary.json'}",
          flush=True)
    return s


# --- metrics --------------------------------------------------------------------------------

def glass_front(run_dir: str, front_command: list[str], out: str) -> dict:
    """{front_connected, failed_length} (m, lab frame) at t = 20 µs, by failure_front.py; its
    CSV `out` is kept as a cache (remade when older than the run's summary.json or without
    the failed_length column)."""
    summary = os.path.join(run_dir, "summary.json")
    fresh = os.path.isfile(out) and os.path.getmtime(out) >= os.path.getmtime(summary)
    if fresh:
        with open(out) as f:
            fresh = "failed_length" in f.readline().strip().split(",")
    if not fresh:
        cmd = front_command + [os.path.join(HERE, "failure_front.py"), run_dir, "--out", out]
        r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if r.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} failed:\n{r.stdout}")
    with open(out, newline="") as f:
        rows = [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
    row = min(rows, key=lambda r: abs(r["time"] - GLASS_TIME))
    if abs(row["time"] - GLASS_TIME) > 1e-9:
        raise RuntimeError(f"{out}: no frame at {GLASS_TIME * 1e6:g} us (nearest {row['time'] * 1e6:g} us)")
    shift = GLASS_COM_SPEED * row["time"]
    return {k: (row[k] if math.isfinite(row[k]) else 0.0) + shift for k in GLASS_METRICS}


def bc4_record(run_dir: str) -> dict:
    """Probe A's record, its precursor amplitude (check_plate_precursor's definition) and the
    result of check_plate_precursor's scene checks."""
    import check_plate_precursor
    import impedance_match as im
    import plate_velocity as pv

    probe = pv.read_probe(run_dir, "A")
    # exactly what check_plate_precursor.main measures: precursor() with the impedance-match level
    u_ref = im.estimate("bc4", im.load_library()).precursor_u
    amplitude = pv.precursor(probe["time"], probe["vx"], u_ref)["amplitude"]
    text = io.StringIO()
    with contextlib.redirect_stdout(text):
        rc = check_plate_precursor.main([run_dir, "--postprocess", HERE, "--case", "bc4",
                                         "--amplitude-tol", "1e9", "--arrival-tol", "1e9"])
    fails = [line for line in text.getvalue().splitlines() if line.startswith("FAIL")]
    return {"t": probe["time"], "v": probe["vx"], "amplitude": amplitude,
            "check": "" if rc == 0 else "; ".join(fails) or "check_plate_precursor failed"}


def row_for(p: Point, run_dir: str, s: dict | None, notes: str, glass_metric: str = GLASS_METRICS[0]) -> dict:
    row = {c: "" for c in COLUMNS}
    row.update(scene=p.scene, spacing=p.spacing, reconstruction=p.reconstruction, jh2_update=p.jh2_update,
               cfl=p.cfl, run_dir=run_dir, notes=notes, is_reference=0, status=(s or {}).get("status", "missing"))
    if s:
        row.update(particles=s["particles"], steps=s["steps"], particle_steps=s["particles"] * s["steps"],
                   wall_seconds=s["wall_seconds"], threads=s.get("threads", ""))
    if p.scene in GLASS_SCENES:
        row.update(error_metric=f"|{glass_metric} - reference| at 20 us (half model)", error_unit="m")
    else:
        row.update(error_metric="L1 time-mean |vx_A - reference|", error_unit="m/s")
    return row


def point_from_run(scene: str, run_dir: str) -> Point:
    """The grid point an external reference run was made with (from its case.toml)."""
    import tomllib
    with open(os.path.join(run_dir, "case.toml"), "rb") as f:
        doc = tomllib.load(f)
    n = doc.get("numerics", {})
    import impedance_match as im
    return Point(scene, im.parse_quantity(doc["scene"]["spacing"]), n.get("reconstruction", "muscl"),
                 n.get("jh2_update", "explicit"), float(n.get("cfl", DEFAULT_CFL)))


def fill_errors(scene: str, rows: list[dict], ref: dict, front_command: list[str],
                glass_metric: str = GLASS_METRICS[0]) -> None:
    """Metric and error of every completed row against the reference row `ref`."""
    done = [r for r in rows if r["status"] == "completed"]
    if ref["status"] != "completed":
        print(f"{scene}: the reference {ref['run_dir']} is not completed; errors left empty", file=sys.stderr)
        return
    if scene in GLASS_SCENES:
        for r in done:
            r.update(glass_front(r["run_dir"], front_command, r["front_cache"]))
        x_ref = ref[glass_metric]
        for r in done:
            r["error"] = abs(r[glass_metric] - x_ref)
        return
    import plate_velocity as pv
    recs = {r["run_dir"]: bc4_record(r["run_dir"]) for r in done}
    R = recs[ref["run_dir"]]
    for r in done:
        rec = recs[r["run_dir"]]
        dmax, l1 = pv.history_difference(R["t"], R["v"], rec["t"], rec["v"])
        r.update(error=l1, max_velocity_error=dmax, precursor_amplitude=rec["amplitude"],
                 precursor_error=rec["amplitude"] / R["amplitude"] - 1)
        if rec["check"]:
            r["notes"] += "; scene check: " + rec["check"]


def regularised_case(runs_dir: str, rate: float, dry_run: bool) -> str:
    """The glass_regularised scene's case file: the half model with a glass of its own
    (run_front_convergence.case_text: the rate limit and bulking in tension), written once;
    a different rate limit is refused rather than mixed with the runs already made."""
    path = os.path.join(runs_dir, "glass_regularised", "case.toml")
    text = run_front_convergence.case_text(rate, bulking_in_tension=True)
    if os.path.isfile(path):
        with open(path) as f:
            if f.read() != text:
                raise ValueError(f"{path} is the case of another rate limit (or an older half model): "
                                 "use another --runs-dir")
    elif not dry_run:
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(text)
    return path


def kept_rows(path: str, scenes: list[str]) -> list[dict]:
    """The rows of an existing study CSV whose scene is not re-run now (so that one scene
    can be re-run without losing the others)."""
    if not os.path.isfile(path):
        return []
    with open(path, newline="") as f:
        return [r for r in csv.DictReader(f) if r.get("scene") not in scenes]


def write_csv(path: str, rows: list[dict]) -> None:
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: (repr(float(v)) if isinstance(v, float) else v) for k, v in r.items() if k in COLUMNS})
    os.replace(tmp, path)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--grid", choices=sorted(GRIDS), default="full")
    ap.add_argument("--scenes", default="glass,bc4", help="comma-separated: glass, glass_regularised, bc4")
    ap.add_argument("--rate-limit", type=float, default=DEFAULT_RATE_LIMIT, metavar="PER_US",
                    help="the glass_regularised scene's damage_rate_limit, 1/us (default 0.5)")
    ap.add_argument("--runs-dir", default=os.path.join(ROOT, "runs", "speed_accuracy"))
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--shard", default=os.path.join(ROOT, "build", "solver", "app", "shard"))
    ap.add_argument("--out", default=os.path.join(ROOT, "figures", "speed_accuracy.csv"))
    ap.add_argument("--plot", help="PNG (default: --out with .png)")
    ap.add_argument("--reference-glass", metavar="DIR", help="an external glass reference run (half model)")
    ap.add_argument("--reference-glass-regularised", metavar="DIR",
                    help="an external glass_regularised reference run (half model, the same material)")
    ap.add_argument("--reference-bc4", metavar="DIR", help="an external BC4 reference run (same coarsening)")
    ap.add_argument("--glass-metric", choices=GLASS_METRICS, default=GLASS_METRICS[0],
                    help="the glass error's quantity at 20 us (default failed_length, which converges)")
    ap.add_argument("--front-command", default="xvfb-run -a pvpython",
                    help="interpreter for failure_front.py (default: xvfb-run -a pvpython)")
    ap.add_argument("--rerun-failed", action="store_true", help="rerun grid points whose run failed numerically")
    ap.add_argument("--dry-run", action="store_true", help="print the shard commands only")
    ap.add_argument("--advice", action="append", default=[], metavar="SCENE=TARGET",
                    help="after the study, the cheapest point with error <= TARGET (SI; see speed_accuracy.py)")
    a = ap.parse_args(argv)

    wanted = [s.strip() for s in a.scenes.split(",") if s.strip()]
    bad = [s for s in wanted if s not in GRIDS[a.grid]]
    if bad or a.threads < 1 or not a.rate_limit > 0:
        print(f"run_speed_accuracy.py: unknown scene(s) {bad}" if bad else
              "--threads must be >= 1" if a.threads < 1 else "--rate-limit must be > 0", file=sys.stderr)
        return 1
    if not a.dry_run and not os.access(a.shard, os.X_OK):
        print(f"run_speed_accuracy.py: no shard binary at {a.shard} (--shard PATH)", file=sys.stderr)
        return 1
    external = {"glass": a.reference_glass, "glass_regularised": a.reference_glass_regularised,
                "bc4": a.reference_bc4}
    front_command = shlex.split(a.front_command)

    all_rows = []
    try:
        for scene in wanted:
            g = GRIDS[a.grid][scene]
            if scene == "bc4":
                check_bc4_window(g.end_time)
            points = grid_points(g, scene)
            print(f"{scene}: {len(points)} runs ({a.grid} grid) in {os.path.join(a.runs_dir, scene)}", flush=True)
            scene_case = regularised_case(a.runs_dir, a.rate_limit, a.dry_run) if scene == "glass_regularised" else None
            rows = []
            for p in points:
                case, sets, notes = scene_overrides(p, g.end_time)
                if scene_case:
                    case, notes = scene_case, notes + f"; glass with damage_rate_limit {a.rate_limit:g} 1/us and bulking_in_tension ({case})"
                run_dir = os.path.join(a.runs_dir, scene, p.name)
                s = run_point(a.shard, case, sets, run_dir, a.threads, a.rerun_failed, a.dry_run)
                rows.append(row_for(p, run_dir, s, notes, a.glass_metric))
                rows[-1]["front_cache"] = os.path.join(run_dir, "failure_front.csv")
            if external[scene]:
                ref_dir = os.path.abspath(external[scene])
                s = read_summary(ref_dir)
                ref = row_for(point_from_run(scene, ref_dir), ref_dir, s, "external reference", a.glass_metric)
                # the external run's directory is left untouched: its front CSV goes here
                ref["front_cache"] = os.path.join(a.runs_dir, scene,
                                                  f"external_{os.path.basename(ref_dir)}_failure_front.csv")
                rows.append(ref)
            else:
                ref = rows[points.index(g.reference)]
                ref["notes"] += "; reference (the grid's finest point)"
            ref["is_reference"] = 1
            if not a.dry_run:
                fill_errors(scene, rows, ref, front_command, a.glass_metric)
            all_rows += rows
    except (ValueError, RuntimeError, OSError) as e:
        print(f"run_speed_accuracy.py: {e}", file=sys.stderr)
        return 1
    if a.dry_run:
        return 0
    kept = kept_rows(a.out, wanted)
    write_csv(a.out, kept + all_rows)
    print(f"wrote {a.out} ({len(all_rows)} rows, {len(kept)} kept from other scenes)")
    plot = a.plot or os.path.splitext(a.out)[0] + ".png"
    return speed_accuracy.main([a.out, "--out", plot] + [x for t in a.advice for x in ("--advice", t)])


if __name__ == "__main__":
    sys.exit(main())
