"""One ParaView frame of a run drawn offscreen with VTK (Debian's python3-vtk9) into a PNG: the particles
(their outline polygons from particles_K.vtp) coloured by speed, the contact lines of contacts_K.vtp as
black tubes of radius proportional to the force, the walls of walls.vtp. What ParaView would show for
`paraview RUN_DIR/frames.pvd`, without a display.

    /usr/bin/python3 tools/vtk_screenshot.py RUN_DIR OUT.png [--frame K] [--size 800]

K: the frame's number (default: the middle one of frames.pvd). Without an X display, run it under
`xvfb-run -a` if VTK's offscreen window cannot open (Debian's VTK is built for X).
"""

import argparse
import os
import sys
import xml.etree.ElementTree as ET

import vtk


def reader(path):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    if r.GetOutput().GetNumberOfCells() == 0 and not os.path.exists(path):
        sys.exit(f"{path}: no such file")
    return r


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("png")
    ap.add_argument("--frame", type=int, help="frame number K (default: the middle one)")
    ap.add_argument("--size", type=int, default=800, help="px, the longer side")
    a = ap.parse_args()

    pvd = os.path.join(a.run, "frames.pvd")
    if not os.path.exists(pvd):
        sys.exit(f"{pvd}: no such file (run with measure.frame_interval > 0 and vtk in measure.frame_formats)")
    sets = ET.parse(pvd).getroot().findall("./Collection/DataSet")
    frames = [(float(d.get("timestep")), d.get("file")) for d in sets if d.get("part") == "0"]
    if not frames:
        sys.exit(f"{pvd}: no frames")
    k = len(frames) // 2 if a.frame is None else a.frame
    if not 0 <= k < len(frames):
        sys.exit(f"--frame {k}: {pvd} has frames 0 to {len(frames) - 1}")
    t, particles_file = frames[k]
    particles = reader(os.path.join(a.run, particles_file))
    contacts = reader(os.path.join(a.run, particles_file.replace("particles_", "contacts_")))
    walls = reader(os.path.join(a.run, "frames", "walls.vtp"))

    # particles: colour = |velocity| (a cell array of 3 components, its magnitude)
    pm = vtk.vtkPolyDataMapper()
    pm.SetInputConnection(particles.GetOutputPort())
    pm.SetScalarModeToUseCellFieldData()
    pm.SelectColorArray("velocity")
    pm.ScalarVisibilityOn()
    lut = vtk.vtkLookupTable()
    lut.SetHueRange(0.667, 0.0)  # blue (slow) to red (fast)
    lut.SetVectorModeToMagnitude()
    lut.Build()
    vel = particles.GetOutput().GetCellData().GetArray("velocity")
    vmax = max(vel.GetRange(-1)[1], 1e-9)
    pm.SetLookupTable(lut)
    pm.SetScalarRange(0, vmax)
    pm.SetColorModeToMapScalars()
    pa = vtk.vtkActor()
    pa.SetMapper(pm)
    pa.GetProperty().EdgeVisibilityOn()
    pa.GetProperty().SetEdgeColor(0.2, 0.2, 0.2)

    # contacts: tubes of radius proportional to the force f, the strongest 0.06 m (the tube filter takes
    # its radius from point scalars: cell data to point data, then radius = f * 0.06 / f_max)
    c2p = vtk.vtkCellDataToPointData()
    c2p.SetInputConnection(contacts.GetOutputPort())
    f = contacts.GetOutput().GetCellData().GetArray("f")
    top = f.GetRange()[1] if f is not None and f.GetNumberOfTuples() else 1.0
    radius = vtk.vtkArrayCalculator()
    radius.SetInputConnection(c2p.GetOutputPort())
    radius.SetAttributeTypeToPointData()
    radius.AddScalarArrayName("f")
    radius.SetFunction(f"f * {0.06 / max(top, 1e-9)!r}")
    radius.SetResultArrayName("radius")
    radius.Update()
    radius.GetOutput().GetPointData().SetActiveScalars("radius")
    tubes = vtk.vtkTubeFilter()
    tubes.SetInputData(radius.GetOutput())
    tubes.SetVaryRadiusToVaryRadiusByAbsoluteScalar()
    tubes.SetNumberOfSides(6)
    cm = vtk.vtkPolyDataMapper()
    cm.SetInputConnection(tubes.GetOutputPort())
    cm.ScalarVisibilityOff()
    ca = vtk.vtkActor()
    ca.SetMapper(cm)
    ca.GetProperty().SetColor(0, 0, 0)

    wm = vtk.vtkPolyDataMapper()
    wm.SetInputConnection(walls.GetOutputPort())
    wm.ScalarVisibilityOff()
    wa = vtk.vtkActor()
    wa.SetMapper(wm)
    wa.GetProperty().SetColor(0.3, 0.3, 0.3)
    wa.GetProperty().SetLineWidth(3)

    bar = vtk.vtkScalarBarActor()
    bar.SetLookupTable(lut)
    bar.SetTitle("speed (m/s)")
    bar.SetNumberOfLabels(3)
    bar.SetWidth(0.08)
    bar.SetHeight(0.3)
    bar.SetPosition(0.86, 0.62)
    for prop in (bar.GetTitleTextProperty(), bar.GetLabelTextProperty()):
        prop.SetColor(0, 0, 0)
        prop.ItalicOff()
        prop.ShadowOff()
    bar.UnconstrainedFontSizeOn()
    bar.GetTitleTextProperty().SetFontSize(max(10, a.size // 50))
    bar.GetLabelTextProperty().SetFontSize(max(9, a.size // 60))
    label = vtk.vtkTextActor()
    label.SetInput(f"{os.path.basename(os.path.normpath(a.run))}  frame {k}  t = {t:.2f} s")
    label.GetTextProperty().SetColor(0, 0, 0)
    label.GetTextProperty().SetFontSize(max(10, a.size // 45))
    label.SetPosition(10, 10)

    ren = vtk.vtkRenderer()
    ren.SetBackground(1, 1, 1)
    for actor in (pa, ca, wa, bar, label):
        ren.AddActor(actor)
    b = particles.GetOutput().GetBounds()
    wb = walls.GetOutput().GetBounds()
    x0, x1 = min(b[0], wb[0]), max(b[1], wb[1])
    y0, y1 = min(b[2], -0.5), max(b[3], 0.5)
    w_px = a.size if x1 - x0 >= y1 - y0 else int(a.size * (x1 - x0) / (y1 - y0))
    h_px = a.size if y1 - y0 > x1 - x0 else int(a.size * (y1 - y0) / (x1 - x0))
    win = vtk.vtkRenderWindow()
    win.SetOffScreenRendering(1)
    win.AddRenderer(ren)
    win.SetSize(w_px, h_px)
    cam = ren.GetActiveCamera()
    cam.ParallelProjectionOn()
    cam.SetFocalPoint((x0 + x1) / 2, (y0 + y1) / 2, 0)
    cam.SetPosition((x0 + x1) / 2, (y0 + y1) / 2, 10)
    cam.SetViewUp(0, 1, 0)
    cam.SetParallelScale(0.55 * (y1 - y0))
    ren.ResetCameraClippingRange()
    win.Render()

    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(win)
    grab.Update()
    png = vtk.vtkPNGWriter()
    tmp = a.png + ".tmp"
    png.SetFileName(tmp)
    png.SetInputConnection(grab.GetOutputPort())
    png.Write()
    os.replace(tmp, a.png)
    print(f"{a.png}: frame {k} (t = {t:.3f} s) of {pvd}, {w_px}x{h_px} px")


if __name__ == "__main__":
    main()
