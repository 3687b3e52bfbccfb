"""Load a Shard run directory (interface.md "Run directory") into numpy.

Works under pvpython (``xvfb-run -a pvpython script.py``) and under Debian's /usr/bin/python3,
which has ParaView's ``vtkmodules`` and numpy. Nothing here needs a display.

    import shard_run
    run = shard_run.Run("runs/bc4")
    run.frames                    # [(time_s, "/abs/path/particles/frame_00000.vtu"), ...]
    f = run.frame_at(20e-6)       # nearest frame: Frame(time, points (n,3), arrays {name: ndarray})
    f.arrays["D"], f.arrays["velocity"][:, 0], f.arrays["stress"]   # stress: (n, 6) XX YY ZZ XY YZ XZ
    f.units["pressure"]           # "Pa": the frame's own FIELD_UNITS
    shard_run.OUTPUT_FIELDS       # the solver's field registry (`shard fields --json`)
    run.history()["total"]        # history.csv columns as arrays (.units: {"total": "J/m", ...})
    run.probe("A")["vx"]          # probe_A.csv columns (header "vx [m/s]" -> key "vx")
    run.summary()["status"]       # summary.json
    shard_run.parse_time("20us")  # 2e-05 (for --time arguments)
    run.case()                    # case.toml as run, parsed (dict; SI numbers)
    run.spacing, run.geometry     # scene.spacing (m), "planar" | "axisymmetric"
    run.body_names()              # ["impactor", "target"]: the "body" array indexes this list
    run.body_index("target")      # 1
    lay = run.layers("target")    # initial lattice layers of a body (see Layers), by particle id
    shard_run.format_time(2e-5)   # "20 µs"
    shard_run.hold_x_display()    # before paraview.simple under xvfb-run (see its docstring)

All values SI, as written by the solver.
"""

from __future__ import annotations

import json
import math
import os
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from decimal import Decimal, InvalidOperation

import numpy as np

def _load_field_registry() -> dict:
    """The solver's field registry (`shard fields --json`, kept in shard_fields.json beside
    this module; a test keeps the two equal)."""
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "shard_fields.json"), encoding="utf-8") as f:
        return json.load(f)


FIELD_REGISTRY = _load_field_registry()
# Output quantities by name: components, type, unit (planar / axisymmetric), meaning.
OUTPUT_FIELDS = {f["name"]: f for f in FIELD_REGISTRY["output_fields"]}
# The point arrays every frame carries with the default [output].fields, plus "id".
DEFAULT_FIELDS = [f["name"] for f in FIELD_REGISTRY["output_fields"] if f["default"]] + ["id"]
PROBE_COLUMNS = ["time", "x", "y", "vx", "vy", "pressure", "sxx", "syy", "sxy", "D"]
HISTORY_COLUMNS = ["time", "step", "dt", "mass", "px", "py", "kinetic", "internal", "total", "max_D",
                   "failed_fraction"]

_TIME_EXPONENTS = {"s": 0, "ms": -3, "us": -6, "µs": -6, "ns": -9}


class RunError(Exception):
    """A run directory is missing a file or holds a malformed one."""


def parse_time(text) -> float:
    """'20us', '20 us', '1.5e-6', '4 ms', 2e-5 -> seconds."""
    if isinstance(text, (int, float)):
        return float(text)
    m = re.fullmatch(r"\s*([-+0-9.eE]+)\s*([a-zµ]*)\s*", str(text))
    if not m:
        raise ValueError(f"not a time: {text!r}")
    unit = m.group(2) or "s"
    if unit not in _TIME_EXPONENTS:
        raise ValueError(f"unknown time unit {unit!r} in {text!r} (use s, ms, us, ns)")
    try:  # decimal arithmetic: "20us" gives exactly the double nearest 2e-05
        return float(Decimal(m.group(1)).scaleb(_TIME_EXPONENTS[unit]))
    except InvalidOperation as e:
        raise ValueError(f"not a time: {text!r}") from e


_X_KEEPALIVE = None


def hold_x_display() -> bool:
    """Keep one connection to $DISPLAY open for the life of the process (best effort).

    Xvfb, as `xvfb-run` starts it, resets itself whenever its last client disconnects, and a
    connection that arrives during the reset fails. ParaView opens a display connection to
    probe the rendering capabilities, closes it, and opens the render window's at once; on a
    busy machine that second connection often lands in the reset and pvpython aborts with
    "bad X server connection" (seen here in about one run in three). Holding a connection open
    from the start means the server never resets while the script runs. Call before
    importing paraview.simple. Returns whether a connection is held.
    """
    global _X_KEEPALIVE
    if _X_KEEPALIVE is not None:
        return True
    if not os.environ.get("DISPLAY"):
        return False
    try:
        import ctypes
        import ctypes.util

        xlib = ctypes.CDLL(ctypes.util.find_library("X11") or "libX11.so.6")
        xlib.XOpenDisplay.restype = ctypes.c_void_p
        xlib.XOpenDisplay.argtypes = [ctypes.c_char_p]
        d = xlib.XOpenDisplay(None)
    except (OSError, AttributeError):
        return False
    if not d:
        return False
    _X_KEEPALIVE = (xlib, d)
    return True


def format_time(t: float) -> str:
    """Seconds -> a short label in the natural unit: 2e-05 -> '20 µs', 2.5e-07 -> '250 ns'."""
    t = float(t)
    if t == 0 or not math.isfinite(t):
        return "0 µs" if t == 0 else str(t)
    for unit, scale in (("s", 1.0), ("ms", 1e-3), ("µs", 1e-6), ("ns", 1e-9)):
        if abs(t) >= scale * 0.9995:
            break
    return f"{t / scale:.4g} {unit}"


def _load_toml(text: str) -> dict:
    try:
        import tomllib  # Python >= 3.11 (Debian bookworm's python3, which pvpython uses)
    except ModuleNotFoundError as e:  # pragma: no cover
        raise RunError("reading case.toml needs Python >= 3.11 (tomllib)") from e
    return tomllib.loads(text)


@dataclass
class Layers:
    """The initial lattice rows and columns of one body's particles, by particle id.

    On the lattice start (method.md §2) a body's particles sit in rows y_l = y0 + (l + ½) Δ.
    `rows` holds l for each particle of the body (by its "id" in the first frame, t = 0), so a
    layer is a Lagrangian set: the particles that *started* in that row, wherever they are now.
    In an axisymmetric rod of radius R with y0 = 0, row 0 is the innermost (axis) layer at
    r = Δ/2 and row n_rows − 1 the outermost (surface) layer at r = R − Δ/2.
    `sign` is +1 for a body on the +x side of x = 0 at t = 0 (mean x > 0), −1 otherwise;
    `cols` counts lattice columns from the body's face nearest x = 0 (column 0) into the body.
    """
    ids: np.ndarray        # ids of the body's particles (sorted)
    rows: np.ndarray       # their row index l, aligned with ids
    n_rows: int
    spacing: float
    sign: float
    cols: np.ndarray = None  # their column index from the face nearest x = 0, aligned with ids
    n_cols: int = 0
    y0: float = 0.0          # the body's lower edge: row l starts at y0 + (l + ½) Δ

    def index_of(self, ids: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(position in self.ids, found) for each id."""
        ids = np.asarray(ids, dtype=np.int64)
        if len(self.ids) == 0:
            return np.zeros(len(ids), dtype=int), np.zeros(len(ids), dtype=bool)
        pos = np.clip(np.searchsorted(self.ids, ids), 0, len(self.ids) - 1)
        return pos, self.ids[pos] == ids

    def row_of(self, ids: np.ndarray) -> np.ndarray:
        """Row index of each id (−1 for ids not in the body)."""
        ids = np.asarray(ids, dtype=np.int64)
        out = np.full(len(ids), -1, dtype=int)
        if len(self.ids) == 0:
            return out
        pos = np.clip(np.searchsorted(self.ids, ids), 0, len(self.ids) - 1)
        ok = self.ids[pos] == ids
        out[ok] = self.rows[pos[ok]]
        return out


def read_pvd(pvd_path) -> list[tuple[float, str]]:
    """The (time, absolute file path) pairs of a ParaView collection, in file order."""
    try:
        root = ET.parse(pvd_path).getroot()
    except (OSError, ET.ParseError) as e:
        raise RunError(f"cannot read {pvd_path}: {e}") from e
    if root.tag != "VTKFile" or root.get("type") != "Collection":
        raise RunError(f"{pvd_path} is not a ParaView collection")
    base = os.path.dirname(os.path.abspath(pvd_path))
    out = []
    for ds in root.iter("DataSet"):
        out.append((float(ds.get("timestep")), os.path.join(base, ds.get("file"))))
    return out


@dataclass
class Frame:
    time: float
    points: np.ndarray                       # (n, 3), z = 0
    arrays: dict = field(default_factory=dict)  # point-data name -> (n,) or (n, k) array
    field_data: dict = field(default_factory=dict)
    path: str = ""

    @property
    def n(self) -> int:
        return int(self.points.shape[0])

    @property
    def units(self) -> dict:
        """Point-array name -> SI unit, as the frame's FIELD_UNITS field data says."""
        return dict(u.split("=", 1) for u in self.field_data.get("FIELD_UNITS", []))


def load_vtu(path, time=None) -> Frame:
    """Point coordinates, point data and field data of one .vtu frame as numpy arrays
    (a .pvtu frame of an MPI run: its pieces read as one dataset)."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLPUnstructuredGridReader, vtkXMLUnstructuredGridReader

    if not os.path.isfile(path):
        raise RunError(f"missing frame {path}")
    r = vtkXMLPUnstructuredGridReader() if str(path).endswith(".pvtu") else vtkXMLUnstructuredGridReader()
    r.SetFileName(str(path))
    r.Update()
    g = r.GetOutput()
    if g is None:
        raise RunError(f"cannot read {path}")
    pts = g.GetPoints()
    points = vtk_to_numpy(pts.GetData()).reshape(-1, 3) if pts is not None else np.zeros((0, 3))
    arrays = {}
    pd = g.GetPointData()
    for i in range(pd.GetNumberOfArrays()):
        a = pd.GetArray(i)
        arrays[a.GetName()] = vtk_to_numpy(a).copy()
    fdata = {}
    fd = g.GetFieldData()
    for i in range(fd.GetNumberOfArrays()):
        a = fd.GetAbstractArray(i)
        if a is None:
            continue
        if a.IsA("vtkStringArray"):  # FIELD_UNITS, BODY_NAMES, MATERIAL_NAMES
            fdata[a.GetName()] = [a.GetValue(k) for k in range(a.GetNumberOfValues())]
        else:
            fdata[a.GetName()] = vtk_to_numpy(a).copy()
    if time is None and "TIME" in fdata:
        time = float(fdata["TIME"][0])
    return Frame(time=float(time) if time is not None else float("nan"), points=points.copy(), arrays=arrays,
                 field_data=fdata, path=str(path))


def split_header_cell(cell: str) -> tuple[str, str]:
    """'vx [m/s]' -> ('vx', 'm/s'); 'vx' -> ('vx', '')."""
    m = re.fullmatch(r"\s*(.*?)\s*\[(.*)\]\s*", cell)
    return (m.group(1), m.group(2)) if m else (cell.strip(), "")


class Table(dict):
    """CSV columns by name ({name: 1-D float array}); `units` maps each name to its unit
    as the header gives it ('m/s', '1' for dimensionless, '' if the header has none)."""
    units: dict


def read_csv(path) -> Table:
    """A CSV with one header line -> {column: 1-D float array} (empty arrays if no rows).

    Header cells may carry a unit, 'vx [m/s]' (Shard's CSVs do): the key is the name before
    the bracket and the unit goes to .units."""
    if not os.path.isfile(path):
        raise RunError(f"missing {path}")
    with open(path) as f:
        cells = [split_header_cell(c) for c in f.readline().strip().split(",")]
        rows = [line.strip().split(",") for line in f if line.strip()]
    n = len(cells)
    data = np.array(rows, dtype=float).reshape(len(rows), n) if rows else np.zeros((0, n))
    t = Table({name: data[:, i] for i, (name, _) in enumerate(cells)})
    t.units = {name: unit for name, unit in cells}
    return t


class Run:
    """A run directory: DIR/particles.pvd, DIR/particles/*.vtu, DIR/*.csv, DIR/summary.json."""

    def __init__(self, directory):
        self.dir = os.path.abspath(str(directory))
        if not os.path.isdir(self.dir):
            raise RunError(f"{directory} is not a directory")
        self.pvd = os.path.join(self.dir, "particles.pvd")
        self._frames = None

    @property
    def frames(self) -> list[tuple[float, str]]:
        if self._frames is None:
            self._frames = read_pvd(self.pvd)
        return self._frames

    @property
    def times(self) -> np.ndarray:
        return np.array([t for t, _ in self.frames])

    def frame(self, index: int) -> Frame:
        t, p = self.frames[index]
        return load_vtu(p, t)

    def nearest_index(self, time) -> int:
        if not self.frames:
            raise RunError(f"{self.pvd} lists no frames")
        return int(np.argmin(np.abs(self.times - parse_time(time))))

    def frame_at(self, time) -> Frame:
        """The frame whose time is nearest `time` (seconds or '20us')."""
        return self.frame(self.nearest_index(time))

    def last_frame(self) -> Frame:
        return self.frame(len(self.frames) - 1)

    def history(self) -> dict:
        return read_csv(os.path.join(self.dir, "history.csv"))

    def probe_names(self) -> list[str]:
        names = []
        for f in sorted(os.listdir(self.dir)):
            m = re.fullmatch(r"probe_(.+)\.csv", f)
            if m:
                names.append(m.group(1))
        return names

    def probe(self, name: str) -> dict:
        return read_csv(os.path.join(self.dir, f"probe_{name}.csv"))

    def summary(self) -> dict:
        path = os.path.join(self.dir, "summary.json")
        try:
            with open(path) as f:
                return json.load(f)
        except (OSError, ValueError) as e:
            raise RunError(f"cannot read {path}: {e}") from e

    def case_toml(self) -> str:
        with open(os.path.join(self.dir, "case.toml")) as f:
            return f.read()

    def case(self) -> dict:
        """DIR/case.toml (the case as run) parsed: numbers in SI, as the solver wrote them."""
        if getattr(self, "_case", None) is None:
            path = os.path.join(self.dir, "case.toml")
            try:
                self._case = _load_toml(self.case_toml())
            except OSError as e:
                raise RunError(f"cannot read {path}: {e}") from e
            except ValueError as e:  # tomllib.TOMLDecodeError
                raise RunError(f"cannot parse {path}: {e}") from e
        return self._case

    @property
    def spacing(self) -> float:
        """scene.spacing of the run, m."""
        try:
            return float(self.case()["scene"]["spacing"])
        except (KeyError, TypeError, ValueError) as e:
            raise RunError(f"{self.dir}/case.toml has no numeric scene.spacing") from e

    @property
    def geometry(self) -> str:
        return str(self.case().get("scene", {}).get("geometry", "planar"))

    @property
    def title(self) -> str:
        return str(self.case().get("scene", {}).get("title", ""))

    def body_names(self) -> list[str]:
        """Body names in case order: the point array "body" is an index into this list."""
        return [str(b["name"]) for b in self.case().get("body", [])]

    def body_index(self, name: str) -> int:
        names = self.body_names()
        if name not in names:
            raise RunError(f"{self.dir}: no body named {name!r} (bodies: {', '.join(names) or 'none'})")
        return names.index(name)

    def layers(self, body: str) -> Layers:
        """The initial lattice rows of `body` (see Layers), from the first frame, which must be
        the t = 0 lattice and carry the "id" and "body" arrays."""
        b = self.body_index(body)
        f0 = self.frame(0)
        for a in ("id", "body"):
            if a not in f0.arrays:
                raise RunError(f"{f0.path} has no point array {a!r} (needed to follow particles)")
        sel = f0.arrays["body"] == b
        if not np.any(sel):
            raise RunError(f"{f0.path}: no particles of body {body!r}")
        spec = self.case()["body"][b]
        y0 = float(spec["y"][0])
        d = self.spacing
        rows = np.floor((f0.points[sel, 1] - y0) / d + 1e-6).astype(int)
        ids = f0.arrays["id"][sel].astype(np.int64)
        order = np.argsort(ids)
        sign = 1.0 if float(np.mean(f0.points[sel, 0])) > 0 else -1.0
        face = float(spec["x"][0]) if sign > 0 else -float(spec["x"][1])  # s·x of the near face
        cols = np.floor((sign * f0.points[sel, 0] - face) / d + 1e-6).astype(int)
        return Layers(ids=ids[order], rows=rows[order], n_rows=int(rows.max()) + 1, spacing=d, sign=sign,
                      cols=cols[order], n_cols=int(cols.max()) + 1, y0=y0)
