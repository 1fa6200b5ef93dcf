"""Render the README's pictures with ParaView from the files that
`make pictures` writes into OUTPUT_DIR (pvbatch under xvfb-run):

    pvbatch docs/render_pictures.py OUTPUT_DIR DOCS_DIR [PICTURE...]

(all pictures, or only the named ones: helix, figure_23_6, coaster, ...).

DOCS_DIR receives (all on a white background, small PNGs):
  helix.png, twisted_cubic.png, viviani.png  the tube coloured by curvature,
                            Frenet frames T (red), N (green), B (blue)
  figure_23_8.png           Viviani's T and B indicatrices on the unit sphere
  figure_23_5.png           the columns of the rotation curve `ellipse`
  figure_23_6.png           gamma[1 - n/17], n = 1..16: rotation vectors in B3(pi)
  figure_23_6_columns.png   the same homotopy by the columns gamma(t) e1, e2
  figure_23_1.png, figure_23_9.png  the ruled surfaces x(u, v) = gamma(u) beta(v)
  coaster.png               the sample coaster's tube coloured by g_vertical
  drive.png                 a synthetic GPS log from above, resolved curvature in colour
A missing input file stops the script with its name (exit status 1).
"""
import os
import sys
import tempfile

import numpy as np
import paraview.simple as ps
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

SIZE = [480, 360]
RED, GREEN, BLUE = [0.85, 0.1, 0.1], [0.1, 0.6, 0.1], [0.1, 0.2, 0.85]
GREY = [0.75, 0.75, 0.78]
HOMOTOPY_N = range(1, 17)  # the panels of Figure 23.6: gamma[1 - n/17]


def need(path):
    if not os.path.isfile(path):
        sys.exit(f"render_pictures.py: missing input {path} (run `make pictures`)")
    return path


def reader(out_dir, base):
    return ps.XMLPolyDataReader(FileName=[need(os.path.join(out_dir, base + ".vtp"))])


def new_view(size=SIZE):
    view = ps.CreateView("RenderView")
    view.ViewSize = list(size)
    view.OrientationAxesVisibility = 0
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    # Translucent spheres: depth peeling sorts their fragments correctly.
    view.EnableRenderOnInteraction = 0
    view.UseFXAA = 1
    return view


def solid(source, view, colour, opacity=1.0, width=None):
    d = ps.Show(source, view)
    d.ColorArrayName = [None, ""]
    d.AmbientColor = d.DiffuseColor = colour
    d.Opacity = opacity
    if width is not None:
        d.LineWidth = width
    return d


def scalar_bar(view, array, title, fmt="%-#6.3g"):
    bar = ps.GetScalarBar(ps.GetColorTransferFunction(array), view)
    bar.Title = title
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.TitleFontSize = bar.LabelFontSize = 14
    bar.RangeLabelFormat = fmt
    bar.AutomaticLabelFormat = 1
    bar.ScalarBarLength = 0.6
    bar.Visibility = 1
    return bar


def label(view, text, size=14, where="Upper Center"):
    t = ps.Text(Text=text)
    d = ps.Show(t, view)
    d.Color = [0, 0, 0]
    d.FontSize = size
    d.WindowLocation = where
    return t


def circle(points):
    return ps.PolyLineSource(Points=[float(x) for x in np.ravel(points)], Closed=1)


def unit_sphere(view, radius=1.0, opacity=0.15, grid=True):
    """The reference sphere: translucent grey, with six meridians and five
    parallels (every 30 degrees) so that curves on it read as on a sphere."""
    solid(ps.Sphere(Radius=radius, ThetaResolution=64, PhiResolution=32), view, GREY, opacity)
    if not grid:
        return
    s = np.linspace(0, 2 * np.pi, 97)[:-1]
    r = radius * 1.002
    lines = [np.c_[r * np.cos(s) * np.cos(m), r * np.cos(s) * np.sin(m), r * np.sin(s)]
             for m in np.radians(np.arange(0, 180, 30))]
    lines += [np.c_[r * np.cos(p) * np.cos(s), r * np.cos(p) * np.sin(s),
                    np.full_like(s, r * np.sin(p))] for p in np.radians(np.arange(-60, 61, 30))]
    # One actor for all the lines: each translucent actor costs depth
    # peeling time in software rendering.
    grid_lines = ps.AppendDatasets(Input=[circle(line) for line in lines])
    solid(grid_lines, view, [0.6, 0.6, 0.65], 0.5, width=1)


def tubes(source, radius, sides=12):
    # Set after construction: a Radius passed to the constructor is replaced
    # by the domain's default (1% of the input's diagonal).
    t = ps.Tube(Input=source)
    t.Radius, t.NumberofSides = radius, sides
    return t


def cell_column(columns, k):
    """Cell k (1, 2, 3) of a _columns.vtp: the points whose `column` is k."""
    th = ps.Threshold(Input=columns, Scalars=["POINTS", "column"])
    th.LowerThreshold, th.UpperThreshold = k - 0.5, k + 0.5
    return ps.ExtractSurface(Input=th)


def camera(view, direction, up=(0, 0, 1), zoom=1.0, bounds=None):
    """Look along -direction at everything shown (or at bounds), then zoom."""
    ps.Render(view)
    cam = view.GetActiveCamera()
    cam.SetFocalPoint(0, 0, 0)
    cam.SetPosition(*direction)
    cam.SetViewUp(*up)
    if bounds is None:
        view.ResetCamera(False)
    else:
        view.ResetCamera(*bounds)
    cam.Zoom(zoom)


def save(view, path, size=SIZE, quiet=False):
    ps.Render(view)
    ps.SaveScreenshot(path, view, ImageResolution=list(size))
    ps.Delete(view)
    if not quiet:
        print("wrote", path, flush=True)


# Per curve: arrow length, camera direction, log colour scale.
CURVES = {"helix": (0.5, (2, -3, 1.6), False),
          "viviani": (0.7, (2, -1, 0.4), False),
          "twisted_cubic": (0.4, (0.3, -1, 0.1), True)}


def frenet_tube(out_dir, docs_dir, name, direction=None):
    """The tube coloured by curvature and the frame at every 50th sample."""
    scale, default_direction, log = CURVES[name]
    view = new_view()
    disp = ps.Show(reader(out_dir, name + "_tube"), view)
    ps.ColorBy(disp, ("POINTS", "curvature"))
    lut = ps.GetColorTransferFunction("curvature")
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lo, hi = ps.servermanager.Fetch(disp.Input).GetPointData().GetArray("curvature").GetRange()
    title = "curvature"
    if hi - lo <= 1e-6 * hi:  # constant (the helix): a range ParaView would pad oddly
        title = f"curvature {0.5 * (lo + hi):.3g}"
        lo, hi = 0.9 * lo, 1.1 * hi
    lut.RescaleTransferFunction(lo, hi)
    if log:
        lut.UseLogScale = 1
    scalar_bar(view, "curvature", title, fmt="%-#5.3g")
    every = ps.MaskPoints(Input=reader(out_dir, name), OnRatio=50, GenerateVertices=0,
                          MaximumNumberofPoints=100000)
    for array, colour in (("T", RED), ("N", GREEN), ("B", BLUE)):
        glyph = ps.Glyph(Input=every, GlyphType="Arrow")
        glyph.OrientationArray = ["POINTS", array]
        glyph.ScaleArray = ["POINTS", "No scale array"]
        glyph.ScaleFactor = scale
        glyph.GlyphMode = "All Points"
        solid(glyph, view, colour)
    camera(view, direction or default_direction, zoom=1.1)
    save(view, os.path.join(docs_dir, name + ".png"))


def figure_23_8(out_dir, docs_dir):
    """Viviani's T (red) and B (blue, with its cusps) on the unit sphere."""
    view = new_view()
    unit_sphere(view)
    columns = reader(out_dir, "viviani_columns")
    solid(tubes(cell_column(columns, 1), 0.012), view, RED)
    solid(tubes(cell_column(columns, 3), 0.012), view, BLUE)
    label(view, "Viviani's curve: T (red), B (blue)")
    camera(view, (4, 2.2, 1.8), zoom=1.25)
    save(view, os.path.join(docs_dir, "figure_23_8.png"))


def columns_view(columns, view, radius, colours=(RED, GREEN, BLUE)):
    for k, colour in zip((1, 2, 3), colours):
        if colour is not None:
            solid(tubes(cell_column(columns, k), radius), view, colour)


def read_columns(path):
    """The columns' points as an (n, 3) array per column 1, 2, 3."""
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    pd = r.GetOutput()
    xyz = vtk_to_numpy(pd.GetPoints().GetData())
    col = vtk_to_numpy(pd.GetPointData().GetArray("column"))
    return [xyz[col == k] for k in (1, 2, 3)]


def figure_23_5(out_dir, docs_dir):
    """The ellipse (23.39), a = 0.9, b = 0.27, by its columns gamma(t) e1,
    e2, e3, and the rigid body's three arms at one instant."""
    view = new_view()
    unit_sphere(view)
    columns_view(reader(out_dir, "ellipse_columns"), view, 0.012)
    cols = read_columns(need(os.path.join(out_dir, "ellipse_columns.vtp")))
    i = len(cols[0]) * 3 // 5  # one instant, where the arms are well apart
    for c, colour in zip(cols, (RED, GREEN, BLUE)):
        arm = ps.Line(Point1=[0, 0, 0], Point2=[float(x) for x in c[i]])
        solid(tubes(arm, 0.01), view, [0.3 + 0.5 * x for x in colour])
        solid(ps.Sphere(Center=[float(x) for x in c[i]], Radius=0.04,
                        ThetaResolution=24, PhiResolution=12), view, colour)
    label(view, "gamma(t) e1 (red), e2 (green), e3 (blue)")
    camera(view, (4, 2.6, 1.6), zoom=1.25)
    save(view, os.path.join(docs_dir, "figure_23_5.png"))


def tile(paths, cols, out_path):
    """One PNG of the images in paths (all the same size), cols per row."""
    imgs = []
    for p in paths:
        r = vtkPNGReader()
        r.SetFileName(p)
        r.Update()
        im = r.GetOutput()
        w, h, _ = im.GetDimensions()
        a = vtk_to_numpy(im.GetPointData().GetScalars())
        imgs.append(a.reshape(h, w, -1)[::-1])  # VTK rows run bottom to top
    rows = [np.concatenate(imgs[i:i + cols], axis=1) for i in range(0, len(imgs), cols)]
    full = np.ascontiguousarray(np.concatenate(rows, axis=0)[::-1])
    h, w, nc = full.shape
    from vtkmodules.vtkCommonDataModel import vtkImageData
    out = vtkImageData()
    out.SetDimensions(w, h, 1)
    arr = numpy_to_vtk(full.reshape(-1, nc), deep=True)
    out.GetPointData().SetScalars(arr)
    wr = vtkPNGWriter()
    wr.SetFileName(out_path)
    wr.SetInputData(out)
    wr.Write()
    print("wrote", out_path, flush=True)


def figure_23_6(out_dir, docs_dir, panel=(120, 120)):
    """gamma[1 - n/17], n = 1..16, four to a row as in the chapter: the
    rotation vectors alpha(t) in the translucent ball B3(pi), and the same
    homotopy by the columns gamma(t) e1, e2 on the unit sphere."""
    with tempfile.TemporaryDirectory() as tmp:
        for kind in ("ball", "columns"):
            paths = []
            for n in HOMOTOPY_N:
                base = f"homotopy_{n:02d}"
                view = new_view(panel)
                if kind == "ball":
                    solid(reader(out_dir, base + "_sphere"), view, GREY, 0.2)
                    for axis in np.eye(3) * np.pi:  # the axes, for depth
                        solid(ps.Line(Point1=list(-axis), Point2=list(axis)), view,
                              [0.55, 0.55, 0.6], width=1)
                    solid(tubes(reader(out_dir, base + "_ball"), 0.07), view, BLUE)
                    camera(view, (6, 3, 2.5), zoom=1.45, bounds=[-np.pi, np.pi] * 3)
                else:
                    unit_sphere(view, opacity=0.15)
                    columns_view(reader(out_dir, base + "_columns"), view, 0.025,
                                 (RED, GREEN, None))
                    camera(view, (4, 2.5, 1.5), zoom=1.45, bounds=[-1, 1] * 3)
                label(view, f"{17 - n}/17", size=11, where="Upper Left Corner")
                paths.append(os.path.join(tmp, f"{kind}_{n:02d}.png"))
                save(view, paths[-1], panel, quiet=True)
            name = "figure_23_6.png" if kind == "ball" else "figure_23_6_columns.png"
            tile(paths, 4, os.path.join(docs_dir, name))


def ruled_surface(out_dir, docs_dir, name, direction, up=(0, 0, 1), zoom=1.0):
    """x(u, v) = gamma(u) beta(v), shaded with its Normals: the side they
    point to gold, the other side blue, so that the sheets that pass
    through each other, and the side that shows, can be told apart."""
    view = new_view()
    d = solid(reader(out_dir, name + "_surface"), view, [0.93, 0.72, 0.3])
    d.Interpolation = "Gouraud"
    d.Specular, d.SpecularPower = 0.25, 30
    d.BackfaceRepresentation = "Surface"
    d.BackfaceAmbientColor = d.BackfaceDiffuseColor = [0.35, 0.5, 0.85]
    camera(view, direction, up, zoom=zoom)
    save(view, os.path.join(docs_dir, name + ".png"))


def top_bar(view, array, title, y, length, fmt="%-#6.3g"):
    """A horizontal scalar bar at the top left, y up from the bottom."""
    bar = scalar_bar(view, array, title, fmt=fmt)
    bar.WindowLocation = "Any Location"
    bar.Orientation = "Horizontal"
    bar.Position = [0.04, y]
    bar.ScalarBarLength = length
    bar.ScalarBarThickness = 10


def coaster(out_dir, docs_dir, size=(480, 260)):
    """The sample coaster (--speed 3 --lift): a tube swept with the rider's
    up (the Frenet N is 0 on straight track) coloured by g_vertical."""
    view = new_view(size)
    track = reader(out_dir, "coaster")
    normals = ps.Calculator(Input=track, ResultArrayName="rider_up_normals",
                            Function="rider_up", ResultNormals=1)
    d = ps.Show(tubes(normals, 1.2, 16), view)
    ps.ColorBy(d, ("POINTS", "g_vertical"))
    lut = ps.GetColorTransferFunction("g_vertical")
    lut.ApplyPreset("Turbo", True)
    d.RescaleTransferFunctionToDataRange(True, False)
    d.Specular = 0.3
    top_bar(view, "g_vertical", "g vertical (g)", 0.78, 0.42, fmt="%-#4.2f")
    view.CameraParallelProjection = 1
    camera(view, (-1.1, -1, 0.5), zoom=2.3)
    save(view, os.path.join(docs_dir, "coaster.png"), size)


def drive(out_dir, docs_dir, size=(480, 300)):
    """A synthetic GPS log (tests/gps/gps_synth.py turns, 5 Hz, 0.5 m noise)
    seen from above: the whole track grey, the samples whose curvature is
    resolved (not degenerate) coloured by it."""
    view = new_view(size)
    # swept with the road's up (rider_up; the Frenet N is 0 where unresolved)
    track = ps.Calculator(Input=reader(out_dir, "drive"), ResultArrayName="road_up",
                          Function="rider_up", ResultNormals=1)
    # the curvature where resolved, -1 (below the range: grey) where degenerate
    shown = ps.Calculator(Input=track, ResultArrayName="resolved",
                          Function="curvature*(1-degenerate)-degenerate")
    d = ps.Show(tubes(shown, 8.0, 12), view)
    ps.ColorBy(d, ("POINTS", "resolved"))
    lut = ps.GetColorTransferFunction("resolved")
    lut.ApplyPreset("Turbo", True)
    lut.RescaleTransferFunction(0.0, shown.PointData["resolved"].GetRange()[1])
    lut.UseBelowRangeColor = 1
    lut.BelowRangeColor = GREY
    d.Specular = 0.2
    top_bar(view, "resolved", "curvature (1/m) where resolved; grey: not", 0.82, 0.5)
    view.CameraParallelProjection = 1
    camera(view, (0, 0, 1), up=(0, 1, 0), zoom=1.1)
    save(view, os.path.join(docs_dir, "drive.png"), size)


CAM_23_1 = ((1, -2, 1.5), 1.15)  # the camera's direction and zoom
CAM_23_9 = ((0.3, -1, 0.25), 1.15)
PICTURES = {
    "helix": lambda o, d: frenet_tube(o, d, "helix"),
    "twisted_cubic": lambda o, d: frenet_tube(o, d, "twisted_cubic"),
    "viviani": lambda o, d: frenet_tube(o, d, "viviani"),
    "figure_23_8": figure_23_8,
    "figure_23_5": figure_23_5,
    "figure_23_6": figure_23_6,
    "figure_23_1": lambda o, d: ruled_surface(o, d, "figure_23_1", CAM_23_1[0], zoom=CAM_23_1[1]),
    "figure_23_9": lambda o, d: ruled_surface(o, d, "figure_23_9", CAM_23_9[0], zoom=CAM_23_9[1]),
    "coaster": coaster,
    "drive": drive,
}


def main(argv):
    if len(argv) < 2 or any(p not in PICTURES for p in argv[2:]):
        sys.exit(__doc__)
    out_dir, docs_dir = argv[:2]
    for p in argv[2:] or PICTURES:
        PICTURES[p](out_dir, docs_dir)


if __name__ == "__main__":
    main(sys.argv[1:])
