"""The ParaView frames read back with a real VTK reader (Debian's python3-vtk9), checked against the CSV
frames of the same run (docs/outputs.md): counts, outline points, cell data, contacts, walls, frames.pvd.

    vtk_readback.py EXITFLOW SCRATCH_DIR     run two small scenes (rounded squares, stadia) and check them
    vtk_readback.py --check RUN_DIR          check an existing run (with vtk and csv frames)

Exit status: 0 all agree, 1 a mismatch (each one printed), 77 VTK is not importable (CTest: skipped).
"""

import csv
import math
import re
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

try:
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
except ImportError as e:
    print(f"skipped: cannot import vtk ({e}); Debian: apt-get install python3-vtk9")
    sys.exit(77)

# The scenes: small, with contacts (particles and walls) in every frame after the first.
SCENES = {
    "squares": ["scenes/granular_silo_squares.yaml", "particles.count=60", "bunker.width=3", "bunker.height=8"],
    "stadia": ["scenes/pedestrian_room_aspect2.yaml", "particles.count=60", "bunker.width=3", "bunker.height=8"],
}
COMMON = ["bunker.settle_time=1", "measure.transient=0", "measure.window=1", "measure.blocks=2",
          "measure.frame_interval=0.2", "measure.frame_formats=[vtk,csv]"]
POINT_TOL = 2e-5  # m: outline points are Float32 (7 digits) on a scene of a few metres

errors = []


def check(ok, what):
    if not ok:
        errors.append(what)
    return ok


def close(a, b, tol=1e-9):
    return abs(a - b) <= tol * max(1.0, abs(a), abs(b))


def read_csv(path):
    with open(path, newline="") as fh:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(fh)]


def read_vtp(path):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    if r.GetErrorCode() or r.GetOutput() is None:
        raise RuntimeError(f"{path}: VTK cannot read it")
    return r.GetOutput()


def cell_array(poly, name, path):
    a = poly.GetCellData().GetArray(name)
    if not check(a is not None, f"{path}: no cell data '{name}'"):
        return None
    return vtk_to_numpy(a)


def cells(poly):
    """The point indices of every cell (polygon or line), in order."""
    ids = vtk.vtkIdList()
    out = []
    for c in range(poly.GetNumberOfCells()):
        poly.GetCellPoints(c, ids)
        out.append([ids.GetId(k) for k in range(ids.GetNumberOfIds())])
    return out


def skeleton_distance(px, py, b):
    """Distance of (px, py) from the particle's skeleton: its centre (disk), its segment (stadium) or the
    nearest vertex (a rounded polygon's outline is made of arcs around its vertices)."""
    x, y, th, h, n = b["x"], b["y"], b["theta"], b["half_length"], int(b["sides"])
    if n >= 3:
        return min(math.hypot(px - x - h * math.cos(th + 2 * math.pi * k / n),
                              py - y - h * math.sin(th + 2 * math.pi * k / n)) for k in range(n))
    ex, ey = math.cos(th), math.sin(th)
    s = max(-h, min(h, (px - x) * ex + (py - y) * ey))  # nearest point on the segment
    return math.hypot(px - x - s * ex, py - y - s * ey)


def check_particles(path, rows):
    poly = read_vtp(path)
    if not check(poly.GetNumberOfCells() == len(rows),
                 f"{path}: {poly.GetNumberOfCells()} cells, the CSV has {len(rows)} bodies"):
        return
    pts = vtk_to_numpy(poly.GetPoints().GetData())
    ids, vel, omega, force = (cell_array(poly, n, path) for n in ("id", "velocity", "omega", "force"))
    for c, (b, cell) in enumerate(zip(rows, cells(poly))):
        where = f"{path}: cell {c} (body {int(b['id'])})"
        check(len(cell) >= 3, f"{where}: {len(cell)} points, not an outline")
        worst = max(abs(skeleton_distance(pts[k][0], pts[k][1], b) - b["r"]) for k in cell)
        check(worst <= POINT_TOL, f"{where}: an outline point is {worst:.3g} m off the shape of radius {b['r']}")
        if ids is not None:
            check(int(ids[c]) == int(b["id"]), f"{where}: id {ids[c]}")
        if vel is not None:
            check(close(vel[c][0], b["vx"]) and close(vel[c][1], b["vy"]) and vel[c][2] == 0,
                  f"{where}: velocity {list(vel[c])}, CSV ({b['vx']}, {b['vy']})")
        if omega is not None:
            check(close(omega[c], b["omega"]), f"{where}: omega {omega[c]}, CSV {b['omega']}")
        if force is not None:
            check(close(force[c][0], b["fx"]) and close(force[c][1], b["fy"]),
                  f"{where}: force {list(force[c])}, CSV ({b['fx']}, {b['fy']})")


def check_contacts(path, rows, bodies):
    poly = read_vtp(path)
    if not check(poly.GetNumberOfCells() == len(rows),
                 f"{path}: {poly.GetNumberOfCells()} lines, the CSV has {len(rows)} contacts"):
        return
    pts = vtk_to_numpy(poly.GetPoints().GetData())
    fn, ft, f, normal = (cell_array(poly, n, path) for n in ("fn", "ft", "f", "normal"))
    by_id = {int(b["id"]): b for b in bodies}
    for c, (row, cell) in enumerate(zip(rows, cells(poly))):
        where = f"{path}: line {c} (contact {int(row['i'])}-{int(row['j'])})"
        i = by_id[int(row["i"])]
        end = by_id[int(row["j"])] if row["j"] >= 0 else {"x": row["cx"], "y": row["cy"]}
        a, b = pts[cell[0]], pts[cell[-1]]
        check(len(cell) == 2 and math.hypot(a[0] - i["x"], a[1] - i["y"]) <= POINT_TOL
              and math.hypot(b[0] - end["x"], b[1] - end["y"]) <= POINT_TOL,
              f"{where}: from ({a[0]}, {a[1]}) to ({b[0]}, {b[1]})")
        for name, arr in (("fn", fn), ("ft", ft), ("f", f)):
            if arr is not None:
                check(close(arr[c], row[name]), f"{where}: {name} {arr[c]}, CSV {row[name]}")
        if normal is not None:
            check(close(normal[c][0], row["nx"]) and close(normal[c][1], row["ny"]), f"{where}: normal {list(normal[c])}")


def check_run(run):
    frames = os.path.join(run, "frames")
    csvs = sorted(n for n in os.listdir(frames) if n.startswith("frame_") and n.endswith(".csv")
                  and "contacts" not in n)
    check(len(csvs) >= 2, f"{frames}: {len(csvs)} CSV frames")
    # frames.pvd: parts 0, 1, 2 at every frame's time, files that exist
    tree = ET.parse(os.path.join(run, "frames.pvd"))
    sets = tree.getroot().findall("./Collection/DataSet")
    check(len(sets) == 3 * len(csvs), f"{run}/frames.pvd: {len(sets)} data sets for {len(csvs)} frames")
    n_contacts = n_wall_contacts = 0
    walls_files = []  # part 2 of each frame
    for k, name in enumerate(csvs):
        bodies = read_csv(os.path.join(frames, name))
        stem = name[len("frame_"):-len(".csv")]
        contacts = read_csv(os.path.join(frames, f"frame_{stem}_contacts.csv"))
        n_contacts += len(contacts)
        n_wall_contacts += sum(1 for c in contacts if c["j"] < 0)
        part = {}
        for d in sets[3 * k:3 * k + 3]:
            part[d.get("part")] = d.get("file")
            if bodies:
                check(close(float(d.get("timestep")), bodies[0]["t"]),
                      f"{run}/frames.pvd: timestep {d.get('timestep')}, {name} says {bodies[0]['t']}")
        check(part.get("0") == f"frames/particles_{stem}.vtp" and part.get("1") == f"frames/contacts_{stem}.vtp"
              and re.fullmatch(r"frames/walls_[0-9]+\.vtp", part.get("2", "")) is not None
              and part["2"][len("frames/walls_"):-len(".vtp")] <= stem
              and os.path.exists(os.path.join(run, part["2"])), f"{run}/frames.pvd: frame {k}: {part}")
        walls_files.append(part["2"])
        check_particles(os.path.join(frames, f"particles_{stem}.vtp"), bodies)
        check_contacts(os.path.join(frames, f"contacts_{stem}.vtp"), contacts, bodies)
    # the checks above must have had something to compare
    check(n_contacts > 0 and n_wall_contacts > 0, f"{run}: {n_contacts} contacts, {n_wall_contacts} with walls")
    # The walls files against walls.csv (the walls at the end): the last one equals it; a bunker's lid over
    # the exit (closed while the pile settles) makes an earlier file with exactly that one extra line.
    walls = read_csv(os.path.join(run, "walls.csv"))
    def same(w, l):
        return (math.hypot(l[0] - w["x1"], l[1] - w["y1"]) <= POINT_TOL
                and math.hypot(l[2] - w["x2"], l[3] - w["y2"]) <= POINT_TOL and close(l[4], w["r"]))
    distinct = list(dict.fromkeys(walls_files))
    for n, f in enumerate(distinct):
        poly = read_vtp(os.path.join(run, f))
        pts = vtk_to_numpy(poly.GetPoints().GetData())
        radius = cell_array(poly, "radius", f)
        lines = [(pts[c[0]][0], pts[c[0]][1], pts[c[-1]][0], pts[c[-1]][1], radius[k] if radius is not None else 0.0)
                 for k, c in enumerate(cells(poly))]
        for w in walls:
            check(any(same(w, l) for l in lines), f"{run}/{f}: no line for wall {w}")
        extra = [l for l in lines if not any(same(w, l) for w in walls)]
        if n == len(distinct) - 1:
            check(not extra, f"{run}/{f}: the last walls file has lines that walls.csv has not: {extra}")
        else:
            lid = len(extra) == 1 and abs(extra[0][1]) < 1e-9 and abs(extra[0][3]) < 1e-9 and extra[0][0] < 0 < extra[0][2]
            check(lid, f"{run}/{f}: an earlier walls file should differ by the exit's lid only: {extra}")
    return len(csvs), n_contacts


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "--check":
        runs = [sys.argv[2]]
    elif len(sys.argv) == 3:
        exitflow, scratch = sys.argv[1:]
        shutil.rmtree(scratch, ignore_errors=True)
        runs = []
        for name, (scene, *sets) in SCENES.items():
            out = os.path.join(scratch, name)
            cmd = [exitflow, "run", scene, "--out", out, "--quiet", "--seed", "1"]
            for s in sets + COMMON:
                cmd += ["--set", s]
            subprocess.run(cmd, check=True)
            runs.append(out)
    else:
        sys.exit(__doc__)
    for run in runs:
        n, c = check_run(run)
        print(f"{run}: {n} frames, {c} contacts read back with VTK {vtk.vtkVersion.GetVTKVersion()}")
    for e in errors[:50]:
        print("MISMATCH", e)
    if errors:
        print(f"{len(errors)} mismatches")
        sys.exit(1)
    print("VTK frames agree with the CSV frames")


if __name__ == "__main__":
    main()
