"""ctest: write a synthetic run directory with a known failure front (no simulation).

    pvpython write_synthetic_run.py DIR

Axisymmetric, Δ = 1 mm, three bodies in case order: `impactor` x ∈ [−10, 0] mm (all failed),
`target` x ∈ [0, 20] mm (20 columns k × 5 rows l), `witness` x ∈ [30, 40] mm (all failed:
a tracker that ignored the body would report 40 mm). Frames at t = n µs, n = 0..3. The
target moves at u = 100 m/s in x and swells radially (y = y0 (1 + 0.02 n)), and each frame
lists the particles in a different random order, so only a tracker that follows ids and
initial layers gets the answers right. In frame n ≥ 1, target particle (k, l) has
    D = 1      for k <  c(n, l) = 2n + (+1 on the surface row l = 4, −1 on the axis row l = 0, else 0)
    D = 0.985  for k == c(n, l)          (below the 0.99 threshold, above 0.98)
    D = 0      beyond,
plus, in frame 3 only, an isolated failed particle at (k, l) = (15, 1): it sets `front` but
not `front_connected`. front_section (ring-volume weights ∝ y = (l + ½) Δ, total 12.5 per
column): at threshold 0.99 column 2n − 1 has rows 1–4 failed (12/12.5 ≥ ½) and column 2n
only row 4 (4.5/12.5 < ½), so it is column 2n − 1; at 0.98 (the band counts) column 2n.
failed_length (columns 1 mm apart, so each slab is 1 mm and the face is 0.5 mm before column
0): the face's distance plus the failed fractions' sum, at 0.99 (2n − 1) whole columns + 12/12.5
+ 4.5/12.5 (+ 1.5/12.5 for the spot in frame 3) mm; at 0.98 one whole column more. Writes
DIR/expected.csv (threshold 0.99, plane x = 0) and
DIR/expected_t098_v100.csv (threshold 0.98, plane x = 100 m/s · t), in failure_front.py's
columns, from these formulas.
"""
import os
import shutil
import sys

import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import VTK_VERTEX, vtkCellArray, vtkUnstructuredGrid
from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridWriter

out = os.path.abspath(sys.argv[1])
shutil.rmtree(out, ignore_errors=True)
os.makedirs(os.path.join(out, "particles"), exist_ok=True)
MM, US = 1e-3, 1e-6
U = 100.0  # m/s
NCOL, NROW = 20, 5
bodies = [("impactor", -10, 0), ("target", 0, 20), ("witness", 30, 40)]

# Materials as the case as run writes them: the impactor and the target can fail (JH-2),
# the witness has no damage model (render_damage.py draws it grey whatever its D array says).
materials = {"impactor": "glass", "target": "glass", "witness": "steel"}
with open(os.path.join(out, "case.toml"), "w") as f:
    f.write('[scene]\ntitle = "synthetic failure front"\ngeometry = "axisymmetric"\n'
            'spacing = 1e-03\nend_time = 3e-06\n\n')
    f.write('[[material]]\nname = "glass"\neos = "jh2_polynomial"\nstrength = "jh2"\nrho0 = 2530.0\n'
            'G = 3.04e10\nK1 = 4.54e10\n\n')
    f.write('[[material]]\nname = "steel"\neos = "linear"\nstrength = "von_mises"\nrho0 = 7800.0\n'
            'G = 8e10\nK = 1.6e11\n\n')
    for name, x0, x1 in bodies:
        f.write(f'[[body]]\nname = "{name}"\nmaterial = "{materials[name]}"\nshape = "rectangle"\n'
                f'x = [{x0 * MM!r}, {x1 * MM!r}]\ny = [0.0, 0.005]\nvelocity = [0.0, 0.0]\n\n')

# Lattice (t = 0): body index, column, row, initial position.
recs = []
for b, (name, x0, x1) in enumerate(bodies):
    for k in range(x1 - x0):
        for l in range(NROW):
            recs.append((b, k, l, (x0 + k + 0.5) * MM, (l + 0.5) * MM))
body = np.array([r[0] for r in recs], dtype=np.int32)
col = np.array([r[1] for r in recs])
row = np.array([r[2] for r in recs])
X0 = np.array([r[3] for r in recs])
Y0 = np.array([r[4] for r in recs])
ids = (1000 + 7 * np.arange(len(recs))).astype(np.int32)  # unique, not 0..n-1
rng = np.random.default_rng(5)


def c(n, l):
    return 2 * n + (1 if l == NROW - 1 else -1 if l == 0 else 0)


def damage(n):
    D = np.where(body == 1, 0.0, 1.0)
    if n >= 1:
        for i in np.flatnonzero(body == 1):
            ci = c(n, row[i])
            D[i] = 1.0 if col[i] < ci else 0.985 if col[i] == ci else 0.0
    if n == 3:
        D[(body == 1) & (col == 15) & (row == 1)] = 1.0
    return D


pvd = ['<?xml version="1.0"?>', '<VTKFile type="Collection" version="1.0" byte_order="LittleEndian">',
       "  <Collection>"]
for n in range(4):
    t = n * US
    x = np.where(body == 1, X0 + U * t, X0)
    y = np.where(body == 1, Y0 * (1 + 0.02 * n), Y0)
    D = damage(n)
    perm = rng.permutation(len(recs))
    pts = np.column_stack([x, y, np.zeros_like(x)])[perm]
    g = vtkUnstructuredGrid()
    p = vtkPoints()
    p.SetData(numpy_to_vtk(np.ascontiguousarray(pts), deep=True))
    g.SetPoints(p)
    cells = vtkCellArray()
    for i in range(len(perm)):
        cells.InsertNextCell(1)
        cells.InsertCellPoint(i)
    g.SetCells(VTK_VERTEX, cells)
    vel = np.zeros((len(perm), 3))
    vel[:, 0] = np.where(body == 1, U, 0.0)[perm]
    for name, arr in (("D", D[perm]), ("velocity", vel), ("body", body[perm]), ("id", ids[perm]),
                      ("material", np.zeros(len(perm), dtype=np.int32))):
        a = numpy_to_vtk(np.ascontiguousarray(arr), deep=True)
        a.SetName(name)
        g.GetPointData().AddArray(a)
    w = vtkXMLUnstructuredGridWriter()
    w.SetFileName(os.path.join(out, "particles", f"frame_{n:05d}.vtu"))
    w.SetInputData(g)
    w.Write()
    pvd.append(f'    <DataSet timestep="{t!r}" group="" part="0" file="particles/frame_{n:05d}.vtu"/>')
pvd += ["  </Collection>", "</VTKFile>"]
with open(os.path.join(out, "particles.pvd"), "w") as f:
    f.write("\n".join(pvd) + "\n")


def expected(threshold_band, V):
    """Rows of the expected CSV. threshold_band: the 0.985 band counts as failed."""
    lines = ["time,front,front_surface,front_axis,front_connected,front_section,failed_length"]
    for n in range(4):
        t = n * US
        if n == 0:
            lines.append(f"{t!r},nan,nan,nan,nan,nan,nan")
            continue
        last = {l: c(n, l) - (0 if threshold_band else 1) for l in range(NROW)}  # last failed column
        dist = lambda k: (k + 0.5) * MM + U * t - V * t  # noqa: E731
        conn = max(dist(last[l]) for l in range(NROW))
        front = max(conn, dist(15)) if n == 3 else conn
        section = dist(2 * n if threshold_band else 2 * n - 1)
        whole = 2 * n if threshold_band else 2 * n - 1  # columns failed across the whole section
        failed = (whole + 12 / 12.5 + 4.5 / 12.5 + (1.5 / 12.5 if n == 3 else 0.0)) * MM
        length = dist(0) - 0.5 * MM + failed
        lines.append(f"{t!r},{front!r},{dist(last[NROW - 1])!r},{dist(last[0])!r},{conn!r},{section!r},{length!r}")
    return "\n".join(lines) + "\n"


with open(os.path.join(out, "expected.csv"), "w") as f:
    f.write(expected(False, 0.0))
with open(os.path.join(out, "expected_t098_v100.csv"), "w") as f:
    f.write(expected(True, U))
print(f"wrote a synthetic run of {len(recs)} particles, 4 frames, to {out}")
