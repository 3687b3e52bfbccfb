"""The speed–accuracy figure's logic on a synthetic study CSV with a known answer.

    /usr/bin/python3 tests/postprocess/check_speed_accuracy.py POSTPROCESS_DIR OUT_DIR

Writes OUT_DIR/synthetic_speed_accuracy.csv (two scenes, costs and errors chosen by hand, with
dominated points of every kind: more cost and more error, equal cost and more error, equal error
and more cost; an exact duplicate pair; the reference row with error 0; a failed run with no
error), then checks postprocess/speed_accuracy.py:
  - pareto_front() returns exactly the hand-picked non-dominated rows, in order of cost;
  - cheapest_meeting() (the --advice logic) picks the known cheapest row for several targets,
    returns None when no row is accurate enough, and its pick is always on the Pareto front;
  - the command line (main with --advice) prints the advised point and writes a non-empty PNG.
No wall-clock assertions: the costs are numbers in the file. Exit 0 on success, 1 on failure.
"""

from __future__ import annotations

import contextlib
import csv
import io
import os
import sys

# (label, scene, wall_seconds, error, is_reference); the label is stored as run_dir.
ROWS = [
    ("gA", "glass", 10, 5e-3, 0),    # Pareto
    ("gB", "glass", 20, 6e-3, 0),    # dominated by gA (more cost, more error)
    ("gC", "glass", 40, 2e-3, 0),    # Pareto
    ("gD", "glass", 40, 3e-3, 0),    # dominated by gC (same cost, more error)
    ("gE", "glass", 100, 1e-3, 0),   # Pareto
    ("gF", "glass", 200, 1e-3, 0),   # dominated by gE (same error, more cost)
    ("gG", "glass", 300, 0.5e-3, 0),  # Pareto
    ("gR", "glass", 1000, 0.0, 1),   # the reference: error 0 by construction, not a candidate
    ("gX", "glass", 50, None, 0),    # a failed run: no error, not a candidate
    ("ba", "bc4", 5, 50.0, 0),       # Pareto
    ("bb", "bc4", 8, 50.0, 0),       # dominated by ba
    ("bc", "bc4", 8, 30.0, 0),       # Pareto
    ("bd", "bc4", 30, 10.0, 0),      # Pareto
    ("be", "bc4", 30, 10.0, 0),      # Pareto too: an exact tie with bd, neither dominates
    ("bf", "bc4", 60, 40.0, 0),      # dominated by bc and bd
    ("bR", "bc4", 900, 0.0, 1),      # the reference
]
PARETO = {"glass": ["gA", "gC", "gE", "gG"], "bc4": ["ba", "bc", "bd", "be"]}
# (scene, target, expected label or None)
ADVICE = [("glass", 2.5e-3, "gC"), ("glass", 1e-3, "gE"), ("glass", 5e-3, "gA"), ("glass", 1e-2, "gA"),
          ("glass", 1e-4, None), ("bc4", 35.0, "bc"), ("bc4", 10.0, "bd"), ("bc4", 9.0, None)]


def write_csv(path: str) -> None:
    cols = ["scene", "spacing", "reconstruction", "jh2_update", "cfl", "particles", "steps", "particle_steps",
            "wall_seconds", "threads", "error", "error_metric", "error_unit", "is_reference", "status", "run_dir",
            "notes"]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols)
        w.writeheader()
        for i, (label, scene, wall, err, ref) in enumerate(ROWS):
            glass = scene == "glass"
            w.writerow({"scene": scene, "spacing": (1e-3, 0.5e-3, 0.25e-3)[i % 3] if glass else (40e-6, 20e-6)[i % 2],
                        "reconstruction": "muscl" if i % 2 else "first_order",
                        "jh2_update": "iterative" if i % 4 >= 2 else "explicit", "cfl": 0.3 if i % 5 else 0.5,
                        "particles": 1000 * (i + 1), "steps": 100, "particle_steps": 1e5 * (i + 1),
                        "wall_seconds": wall, "threads": 1, "error": "" if err is None else err,
                        "error_metric": "synthetic", "error_unit": "m" if glass else "m/s", "is_reference": ref,
                        "status": "failed" if err is None else "completed", "run_dir": label, "notes": ""})


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 2:
        print(__doc__)
        return 1
    sys.path.insert(0, os.path.abspath(argv[0]))
    import speed_accuracy as sa

    os.makedirs(argv[1], exist_ok=True)
    path = os.path.join(argv[1], "synthetic_speed_accuracy.csv")
    png = os.path.join(argv[1], "synthetic_speed_accuracy.png")
    write_csv(path)
    rows = sa.read_rows(path)
    problems = []

    for scene, want in PARETO.items():
        cands = sa.candidates(rows, scene)
        got = [r["run_dir"] for r in sa.pareto_front(cands)]
        if got != want:
            problems.append(f"{scene}: Pareto set {got}, expected {want}")
        front = {r["run_dir"] for r in sa.pareto_front(cands)}
        for scene_, target, label in ADVICE:
            if scene_ != scene:
                continue
            best = sa.cheapest_meeting(cands, target)
            got_label = best["run_dir"] if best else None
            if got_label != label:
                problems.append(f"{scene}: advice for error <= {target:g} is {got_label}, expected {label}")
            if best is not None and got_label not in front:
                problems.append(f"{scene}: advice {got_label} is not on the Pareto front")

    if os.path.exists(png):
        os.remove(png)
    text = io.StringIO()
    with contextlib.redirect_stdout(text):
        rc = sa.main([path, "--out", png, "--advice", "glass=0.0025", "--advice", "bc4=9"])
    out = text.getvalue()
    if rc != 0:
        problems.append(f"speed_accuracy.main returned {rc}")
    if "glass: for" not in out or "it costs 40 s wall" not in out:
        problems.append(f"the glass advice line is missing or wrong:\n{out}")
    if "bc4: no grid point has" not in out:
        problems.append(f"the bc4 advice should report that no point is accurate enough:\n{out}")
    if not (os.path.isfile(png) and os.path.getsize(png) > 1000):
        problems.append(f"{png} was not written or is (nearly) empty")

    print(out, end="")
    for p in problems:
        print("FAIL:", p)
    if not problems:
        print("speed_accuracy: Pareto sets, advice and figure as expected")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
