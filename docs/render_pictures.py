"""Render the README's pictures with ParaView: each curve's tube, coloured
by curvature, with its Frenet frame (T red, N green, B blue) drawn at a few
samples. Run by `make pictures` (pvbatch under xvfb-run):

    pvbatch docs/render_pictures.py OUTPUT_DIR DOCS_DIR NAME...
"""
import os
import sys

import paraview.simple as ps

out_dir, docs_dir, names = sys.argv[1], sys.argv[2], sys.argv[3:]
SCALE = {"helix": 0.6, "viviani": 0.7, "twisted_cubic": 1.5}  # arrow length
ELEVATION = {"twisted_cubic": -60}
for name in names:
    view = ps.CreateView("RenderView")
    view.ViewSize = [480, 360]
    view.OrientationAxesVisibility = 0
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    tube = ps.XMLPolyDataReader(FileName=[os.path.join(out_dir, name + "_tube.vtp")])
    disp = ps.Show(tube, view)
    ps.ColorBy(disp, ("POINTS", "curvature"))
    disp.RescaleTransferFunctionToDataRange(True, False)
    disp.SetScalarBarVisibility(view, True)
    bar = ps.GetScalarBar(ps.GetColorTransferFunction("curvature"), view)
    bar.Title = "curvature"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    curve = ps.XMLPolyDataReader(FileName=[os.path.join(out_dir, name + ".vtp")])
    every = ps.MaskPoints(Input=curve, OnRatio=50, GenerateVertices=0,
                          MaximumNumberofPoints=100000)
    for array, colour in (("T", [0.85, 0.1, 0.1]), ("N", [0.1, 0.6, 0.1]), ("B", [0.1, 0.2, 0.85])):
        glyph = ps.Glyph(Input=every, GlyphType="Arrow")
        glyph.OrientationArray = ["POINTS", array]
        glyph.ScaleFactor = SCALE.get(name, 0.5)
        glyph.GlyphMode = "All Points"
        g = ps.Show(glyph, view)
        g.ColorArrayName = [None, ""]
        g.AmbientColor = g.DiffuseColor = colour
    view.ResetCamera()
    view.GetActiveCamera().Elevation(ELEVATION.get(name, 25))
    view.GetActiveCamera().Azimuth(35)
    view.ResetCamera()
    ps.Render(view)
    ps.SaveScreenshot(os.path.join(docs_dir, name + ".png"), view, ImageResolution=[480, 360])
    ps.Delete(view)
    print("wrote", os.path.join(docs_dir, name + ".png"))
