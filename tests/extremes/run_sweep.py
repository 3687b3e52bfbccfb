#!/usr/bin/python3
"""run_sweep.py SHARD CFL_HARNESS [--work DIR] [--out results.csv]

The full extremes sweep (issue 6), by hand, not in CI; one thread per run:
  * velocity: 10, 100, 500, 1000, 2000, 4000, 8000 m/s, B4C on B4C and glass on glass
    (cases/impact_*.toml, Δ = 0.1 mm, 300 particles), each also with numerics.contact_gap = 0
    (part "velocity_no_gap": the Riemann contact alone) to show where the inter-body
    constraint acts;
  * CFL: 0.05 … 5 on the 10 m/s impact of both materials over 10 us (the CI record is
    shorter), through shard_cfl_beyond (the parser caps numerics.cfl at 1). A run "breaks"
    when it exits 3 or a particle outruns the impact speed by more than 1 % (in an elastic
    impact of free bodies no particle is faster than the flyer was); the relative L2
    distance of the final velocity field from the CFL 0.05 run and max D are reported too
    (over 10 us B4C is damaged even at 10 m/s: reflected waves superpose to ρ0 c_L v =
    0.35 GPa > T = 0.26 GPa);
  * the long run (cases/long_run.toml, > 1e5 steps).
Writes results.csv (one row per run: the invariants.py measurements) and prints a markdown
table of each part.
"""
import argparse
import csv
import os
import subprocess
import sys

import numpy as np

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import invariants  # noqa: E402
import run_reader  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
VELOCITIES = [10, 100, 500, 1000, 2000, 4000, 8000]
CFLS = [0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.8, 0.9, 0.95, 1.0, 1.1, 1.2, 1.5, 2.0, 3.0, 5.0]
COLUMNS = ["part", "material", "velocity", "cfl", "exit", "status", "steps", "particles", "max_D",
           "energy_error", "min_gap", "min_gap_ratio", "max_foreign_fraction", "max_foreign_fraction_sparse", "min_opening_deg",
           "contact_impulses", "max_speed", "min_density", "l2_vs_cfl_0.05",
           "broken", "violations", "failure"]


def run(cmd):
    env = dict(os.environ, OMP_WAIT_POLICY="passive", OMP_NUM_THREADS="1")
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    return p.returncode, p.stderr.strip()


def final_velocity(run_dir):
    f = run_reader.read_vtu(run_reader.read_pvd(run_dir)[-1][1])
    return f["velocity"][np.argsort(f["id"])]


def row(part, material, velocity, cfl, rc, err, run_dir, **bounds):
    m = invariants.measure(run_dir)
    bad = invariants.check(m, health_only=(rc == 3), **bounds)
    s = run_reader.read_summary(run_dir)
    return {"part": part, "material": material, "velocity": velocity, "cfl": cfl, "exit": rc,
            "status": m["status"], "steps": m["steps"], "particles": m["particles"],
            "max_D": m["max_D"], "energy_error": m["energy_error"], "min_gap": m["min_gap"],
            "min_gap_ratio": m["min_gap_ratio"], "max_foreign_fraction": m["max_foreign_fraction"],
            "max_foreign_fraction_sparse": m["max_foreign_fraction_sparse"],
            "min_opening_deg": m["min_opening_deg"],
            "contact_impulses": s.get("contact_impulses", ""),
            "max_speed": m["max_speed"],
            "min_density": m["min_density"], "l2_vs_cfl_0.05": "", "broken": "",
            "violations": "; ".join(bad),
            "failure": s.get("failure", {}).get("message", "") if rc == 3 else ""}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("shard")
    ap.add_argument("cfl_harness")
    ap.add_argument("--work", default="/tmp/shard_extremes_sweep")
    ap.add_argument("--out", default=os.path.join(HERE, "results.csv"))
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    rows = []
    mats = {"b4c": "impact_b4c.toml", "glass": "impact_glass.toml"}

    for part, extra in (("velocity", []), ("velocity_no_gap", ["--set", "numerics.contact_gap=0"])):
        for mat, case in mats.items():
            for v in VELOCITIES:
                d = os.path.join(a.work, "%s_%s_%d" % (part, mat, v))
                rc, err = run([a.shard, "run", os.path.join(HERE, "cases", case), "--out", d, "--threads",
                               "1", "--quiet", "--set", 'body.flyer.velocity=["%d m/s","0 m/s"]' % v] + extra)
                rows.append(row(part, mat, v, 0.3, rc, err, d))
                print(part, mat, v, rc, file=sys.stderr)

    for mat, case in mats.items():
        ref = None
        for c in CFLS:
            d = os.path.join(a.work, "cfl_%s_%g" % (mat, c))
            rc, err = run([a.cfl_harness, os.path.join(HERE, "cases", case), d, repr(c),
                           'body.flyer.velocity=["10 m/s","0 m/s"]', "scene.end_time=10 us",
                           "output.interval=1 us"])
            r = row("cfl", mat, 10, c, rc, err, d, max_speed=10.1)
            if rc == 0:
                v = final_velocity(d)
                if ref is None:
                    ref = v
                r["l2_vs_cfl_0.05"] = float(np.linalg.norm(v - ref) / np.linalg.norm(ref))
            # broken: exit 3, or a particle faster than the impact
            r["broken"] = int(rc != 0 or r["max_speed"] > 10.1)
            rows.append(r)
            print("cfl", mat, c, rc, file=sys.stderr)

    d = os.path.join(a.work, "long_run")
    rc, err = run([a.shard, "run", os.path.join(HERE, "cases", "long_run.toml"), "--out", d,
                   "--threads", "1", "--quiet"])
    rows.append(row("long_run", "b4c", "1000/-300", 0.3, rc, err, d))

    with open(a.out, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        w.writerows(rows)

    def g(x, fmt="%.3g"):
        return fmt % x if isinstance(x, float) else str(x)

    def table(title, header, part, cells):
        print("\n### %s\n" % title)
        print("| " + " | ".join(header) + " |")
        print("|" + "---|" * len(header))
        for r in rows:
            if r["part"] == part:
                print("| " + " | ".join(cells(r)) + " |")

    for part, title in (("velocity", "Impact speed (Δ = 0.1 mm, CFL 0.3, contact_gap 0.5)"),
                        ("velocity_no_gap", "Impact speed, Riemann contact alone (contact_gap 0)")):
        table(title,
              ["material", "v (m/s)", "status", "steps", "max D", "energy error",
               "min inter-body distance / Δ", "smallest opening (deg)",
               "max foreign fraction (full / sparse)", "impulses", "violations"],
              part,
              lambda r: [r["material"], str(r["velocity"]), r["status"], str(r["steps"]),
                         g(r["max_D"]), g(r["energy_error"]), g(r["min_gap"]),
                         "%.0f" % r["min_opening_deg"],
                         g(r["max_foreign_fraction"]) + " / " + g(r["max_foreign_fraction_sparse"]),
                         str(r["contact_impulses"]), r["violations"] or "none"])
    table("CFL (10 m/s impact, 10 us)",
          ["material", "CFL", "exit", "steps", "max D", "max speed (m/s)", "L2 vs CFL 0.05",
           "energy error", "broken"],
          "cfl",
          lambda r: [r["material"], "%g" % r["cfl"], str(r["exit"]), str(r["steps"]), g(r["max_D"]),
                     g(r["max_speed"]),
                     g(r["l2_vs_cfl_0.05"]) if r["l2_vs_cfl_0.05"] != "" else "—",
                     g(r["energy_error"]), "yes" if r["broken"] else "no"])
    r = rows[-1]
    print("\n### Long run\n")
    print("%s steps, %s particles, status %s, energy drift %s, violations: %s" % (
        r["steps"], r["particles"], r["status"], g(r["energy_error"]), r["violations"] or "none"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
