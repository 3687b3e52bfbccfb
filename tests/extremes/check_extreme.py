#!/usr/bin/python3
"""check_extreme.py SHARD CASE RUN_DIR [options] [--set KEY=VALUE ...]

Run `SHARD run CASE --out RUN_DIR --threads 1 --quiet --set …` afresh (or, with --cfl-harness
HARNESS --cfl C, the shard_cfl_beyond harness at Courant number C) and check the run
directory against the invariants of invariants.py. Prints one JSON line of measurements.

Default: the run must complete (exit 0, summary status "completed") and pass every invariant.
--expect-failure: the run must end in a numerical failure — exit 3, one stderr line
"shard: numerical failure at step N, t = …" naming particle, body, field and value, summary
status "failed" with a failure record, a failure checkpoint — and leave a readable run
directory: the PVD parses, every frame it lists parses, and the frames (the last good state
included) pass the invariants.
"""
import argparse
import glob
import json
import os
import re
import shutil
import subprocess
import sys

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import invariants  # noqa: E402
import run_reader  # noqa: E402

DIAGNOSIS = re.compile(r"^shard: numerical failure at step \d+, t = [^:]+: .*particle \d+ of body "
                       r"\S+: \S.* = \S+.* at step \d+, t = \S+ s")


def run(args):
    if os.path.exists(args.run_dir):
        shutil.rmtree(args.run_dir)
    if args.cfl_harness:
        cmd = [args.cfl_harness, args.case, args.run_dir, str(args.cfl)] + args.set
    else:
        cmd = [args.shard, "run", args.case, "--out", args.run_dir, "--threads", "1", "--quiet"]
        for s in args.set:
            cmd += ["--set", s]
    env = dict(os.environ, OMP_WAIT_POLICY="passive", OMP_NUM_THREADS="1")
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    return p.returncode, p.stderr


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("shard")
    ap.add_argument("case")
    ap.add_argument("run_dir")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    ap.add_argument("--cfl-harness", help="path of shard_cfl_beyond")
    ap.add_argument("--cfl", type=float)
    ap.add_argument("--expect-failure", action="store_true")
    ap.add_argument("--max-speed", type=float, help="m/s: no particle faster (physics bound)")
    ap.add_argument("--max-damage", type=float, help="no D above this (physics bound)")
    ap.add_argument("--failed-material", action="store_true",
                    help="D = 1 and P >= 0 after t = 0 (fully failed material, T = 0)")
    ap.add_argument("--max-tension", type=float, help="Pa: no principal stress above this")
    ap.add_argument("--energy-tol", type=float,
                    help="|dE|/E0 bound instead of the round-off bound (axisymmetric runs)")
    ap.add_argument("--refine-energy", action="store_true",
                    help="also run at half the spacing: the energy error must at least halve")
    ap.add_argument("--expect-interpenetration", action="store_true",
                    help="the bodies must interpenetrate (the control run with numerics.contact_gap"
                         " = 0: shows the measure detects what the constraint prevents)")
    ap.add_argument("--min-steps", type=int, default=0)
    ap.add_argument("--expect-field", help="with --expect-failure: the failure's field name")
    a = ap.parse_args()

    rc, err = run(a)
    problems = []
    lines = [l for l in err.splitlines() if l.strip()]
    if a.expect_failure:
        if rc != 3:
            problems.append("exit status %d, expected 3" % rc)
        if len(lines) != 1 or not DIAGNOSIS.match(lines[0]):
            problems.append("expected one diagnosis line on stderr, got %r" % err)
    elif rc != 0:
        problems.append("exit status %d, expected 0; stderr: %s" % (rc, err.strip()))
    try:
        m = invariants.measure(a.run_dir)
    except Exception as e:  # an unreadable run directory is a failure of the test
        print("FAIL: run directory %s unreadable: %s: %s" % (a.run_dir, type(e).__name__, e))
        return 1
    summary = run_reader.read_summary(a.run_dir)
    if a.expect_failure:
        if m["status"] != "failed" or "failure" not in summary:
            problems.append("summary.json status %r, expected failed with a failure record" % m["status"])
        if not glob.glob(os.path.join(a.run_dir, "checkpoints", "t_*.h5")):
            problems.append("no failure checkpoint")
    elif m["status"] != "completed":
        problems.append("summary.json status %r" % m["status"])
    if m["steps"] < a.min_steps:
        problems.append("%d steps < %d" % (m["steps"], a.min_steps))
    problems += invariants.check(m, max_speed=a.max_speed, max_damage=a.max_damage,
                                 failed_material=a.failed_material, max_tension=a.max_tension,
                                 energy_tol=a.energy_tol, health_only=a.expect_failure,
                                 gap=not a.expect_interpenetration)
    if a.expect_interpenetration and m["min_opening_deg"] >= invariants.OPENING_LIMIT_DEG:
        problems.append("expected interpenetration, but no particle is inside another body"
                        " (smallest opening %.0f deg)" % m["min_opening_deg"])
    if a.refine_energy:
        # First order or better: the truncation error of the energy at least halves with Δ.
        half = argparse.Namespace(**vars(a))
        half.run_dir = a.run_dir + "_half_spacing"
        half.set = a.set + ["scene.spacing=%.17g" % (0.5 * m["spacing"])]
        rc2, err2 = run(half)
        if rc2 != 0:
            problems.append("half-spacing run: exit status %d: %s" % (rc2, err2.strip()))
        else:
            m2 = invariants.measure(half.run_dir)
            problems += ["half-spacing run: " + p for p in invariants.check(
                m2, max_speed=a.max_speed, max_damage=a.max_damage, failed_material=a.failed_material,
                max_tension=a.max_tension, energy_tol=a.energy_tol)]
            m["energy_error_half_spacing"] = m2["energy_error"]
            if not m2["energy_error"] <= 0.5 * m["energy_error"]:
                problems.append("energy error does not converge: %.3g at Δ, %.3g at Δ/2"
                                % (m["energy_error"], m2["energy_error"]))
    if a.expect_failure and "failure" in summary:
        m["failure"] = summary["failure"]["message"]
        if a.expect_field and summary["failure"].get("field") != a.expect_field:
            problems.append("failure field %r, expected %r" % (summary["failure"].get("field"), a.expect_field))
    print(json.dumps(m, sort_keys=True))
    for p in problems:
        print("FAIL: " + p)
    if not problems:
        print("ok")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
