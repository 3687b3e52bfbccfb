"""ctest: failure_front.py's headline and fit windows.

    python3 check_front_headline.py POSTPROCESS_DIR SYNTHETIC_RUN_DIR

1. On the synthetic run (write_synthetic_run.py): the first line printed is the attached
   zone (front_connected) at the last frame, 20.5 mm... as the expected CSV says; `front`
   comes after it and is reported as lying beyond the zone (the isolated failed particle).
2. first_jump on a series with a spall-like jump (a rod's front leaping 50 mm in 1 us, over
   1.5 c_L = 8.7 mm/us for glass) finds it, and on a steady advance at c_L finds none;
   growth_end finds where a series stops growing; front_speed with the stop index fits only
   the growth phase, so the slope is the growth speed (5 mm/us here, exactly).
3. attached_by_band at the last frame (n = 3, t = 3 us): the last failed column of row l is
   c(3, l) - 1 = 4 on the axis row, 5 on rows 1-3 and 6 on the surface row, at distance
   (k + 1/2) mm + 0.3 mm, so one band per row gives 4.8 / 5.8 / 5.8 / 5.8 / 6.8 mm — row 1 not
   15.8 mm: its isolated failed particle is not attached — and two bands (rows 0-1, 2-4) give
   5.8 / 6.8 mm. Exact up to the round-off of the written positions (1e-9 relative).
"""
import contextlib
import io
import math
import sys

import numpy as np

sys.path.insert(0, sys.argv[1])
import failure_front as ff  # noqa: E402

problems = []
buf = io.StringIO()
with contextlib.redirect_stdout(buf):
    rc = ff.main([sys.argv[2], "--out", sys.argv[2] + "/front_headline.csv"])
lines = buf.getvalue().splitlines()
print("\n".join(lines))
exp = {}
with open(sys.argv[2] + "/expected.csv") as f:
    head = f.readline().strip().split(",")
    last = f.readlines()[-1].strip().split(",")
    exp = {k: float(v) for k, v in zip(head, last)}
if rc != 0:
    problems.append(f"exit {rc}")
if not lines or not lines[0].startswith("attached failed zone"):
    problems.append("the first line is not the attached zone")
elif f"{exp['front_connected'] * 1e3:.3f} mm" not in lines[0]:
    problems.append(f"headline lacks front_connected = {exp['front_connected'] * 1e3:.3f} mm")
if len(lines) < 2 or not lines[1].startswith("farthest failed particle (front)") or "beyond the attached zone" not in lines[1]:
    problems.append("the second line does not report front beyond the attached zone")

c_L, dx = 5830.0, 0.25e-3
t = np.arange(0, 21) * 1e-6
steady = c_L * t
if ff.first_jump(t, steady, c_L, dx) is not None:
    problems.append("a steady advance at c_L was taken for a jump")
grow = np.minimum(5e3 * t, 40e-3)  # 5 mm/us to 40 mm (8 us), then flat
spall = grow.copy()
spall[18:] = 92e-3  # failure at the far end at 18 us
k = ff.first_jump(t, spall, c_L, dx)
if k != 18:
    problems.append(f"first_jump found {k}, expected 18")
end = ff.growth_end(grow, dx)
if end != 8:
    problems.append(f"growth_end found {end}, expected 8")
series = {"time": t, "front_connected": spall}
slope = ff.front_speed(series, "front_connected", None, None, end + 1)[0]
if not math.isclose(slope, 5e3, rel_tol=1e-9):
    problems.append(f"growth-phase slope {slope} m/s, expected 5000")
import shard_run  # noqa: E402

run = shard_run.Run(sys.argv[2])
last = len(run.frames) - 1
for bands, want in ((5, [4.8, 5.8, 5.8, 5.8, 6.8]), (2, [5.8, 6.8])):
    got = [d * 1e3 for _, _, d in ff.attached_by_band(run, last, bands)]
    if len(got) != len(want) or not all(math.isclose(g, w, rel_tol=1e-9) for g, w in zip(got, want)):
        problems.append(f"attached_by_band with {bands} bands: {got} mm, expected {want}")
buf = io.StringIO()
with contextlib.redirect_stdout(buf):
    ff.main([sys.argv[2], "--out", sys.argv[2] + "/front_bands.csv", "--bands", "2"])
if "rows 0-1 5.800 mm; rows 2-4 6.800 mm" not in buf.getvalue():
    problems.append("--bands 2 does not print rows 0-1 5.800 mm; rows 2-4 6.800 mm")
for p in problems:
    print(f"check_front_headline: {p}", file=sys.stderr)
sys.exit(1 if problems else 0)
