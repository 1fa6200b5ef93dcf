"""Read back the files written by test_vtk_writer with VTK's own reader.

usage: /usr/bin/python3 check_vtk_writer.py OUTDIR

Every value is recomputed here from the same closed forms that
test_vtk_writer.c used to fill it (see fill_sample there). They use only
+ - * / on small integers, which IEEE 754 rounds correctly, so C and numpy
give identical bits and the comparisons below are EXACT (no tolerance).
Exit status: 0 if all checks pass, 1 otherwise (each failure is printed).
"""
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import (VTK_DOUBLE, VTK_FLOAT, VTK_INT,
                                      VTK_UNSIGNED_CHAR)
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

NPTS = 101
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def read(path):
    r = vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    check(r.GetErrorCode() == 0, f"{path}: reader error code {r.GetErrorCode()}")
    return r.GetOutput()


def header(path):
    """The XML part of a .vtp file, up to and including the <AppendedData> tag."""
    with open(path, "rb") as f:
        head = f.read(1 << 16)
    i = head.find(b"<AppendedData")
    return head[: i + 40 if i >= 0 else len(head)].decode("latin-1")


def cells(ca):
    """(offsets, connectivity) of a vtkCellArray as numpy arrays."""
    return (vtk_to_numpy(ca.GetOffsetsArray()).astype(np.int64),
            vtk_to_numpy(ca.GetConnectivityArray()).astype(np.int64))


def expect_array(pd, name, vtk_type, ncomp, want):
    a = pd.GetPointData().GetArray(name)
    check(a is not None, f"array {name} present")
    if a is None:
        return
    check(a.GetDataType() == vtk_type,
          f"{name}: type {a.GetDataTypeAsString()} (want vtk type {vtk_type})")
    check(a.GetNumberOfComponents() == ncomp,
          f"{name}: {a.GetNumberOfComponents()} components, want {ncomp}")
    check(a.GetNumberOfTuples() == NPTS, f"{name}: {a.GetNumberOfTuples()} tuples, want {NPTS}")
    got = vtk_to_numpy(a).reshape(NPTS, ncomp)
    want = np.asarray(want).reshape(NPTS, ncomp)
    check(np.array_equal(got, want), f"{name}: values differ from the closed form "
          f"(max |diff| {np.max(np.abs(got.astype(float) - want.astype(float)))})")


def check_sample(path, compressor, f32_points=False):
    check(os.path.isfile(path), f"{path} exists")
    if not os.path.isfile(path):
        return
    h = header(path)
    # Format promised by fk_vtk_poly_write: appended raw binary, UInt64
    # headers, the requested compressor (none: no compressor attribute).
    check('header_type="UInt64"' in h, f"{path}: UInt64 headers")
    check('<AppendedData encoding="raw">' in h, f"{path}: raw appended data")
    if compressor:
        check(f'compressor="{compressor}"' in h, f"{path}: compressor {compressor}")
    else:
        check("compressor=" not in h, f"{path}: uncompressed")

    pd = read(path)
    check(pd.GetNumberOfPoints() == NPTS, f"{path}: {pd.GetNumberOfPoints()} points")
    i = np.arange(NPTS)
    pts = vtk_to_numpy(pd.GetPoints().GetData())
    if f32_points:
        check(pd.GetPoints().GetDataType() == VTK_FLOAT, f"{path}: float32 points")
        f = i.astype(np.float32)
        want = np.stack([f / np.float32(8), -f / np.float32(4),
                         (i * i).astype(np.float32) / np.float32(16)], axis=1)
    else:
        check(pd.GetPoints().GetDataType() == VTK_DOUBLE, f"{path}: float64 points")
        want = np.stack([i / 7.0, -i / 3.0, (i * i) / 16.0], axis=1)
    check(np.array_equal(pts, want), f"{path}: point coordinates")

    k = np.arange(3)
    expect_array(pd, "f64", VTK_DOUBLE, 3, (i[:, None] + 1.0) / (k[None, :] + 3.0))
    expect_array(pd, "nrm", VTK_DOUBLE, 3, (k[None, :] == (i % 3)[:, None]).astype(float))
    expect_array(pd, "f32", VTK_FLOAT, 1, i.astype(np.float32) / np.float32(8))
    expect_array(pd, "u8", VTK_UNSIGNED_CHAR, 2,
                 np.stack([(7 * i) % 256, (7 * i + 1) % 256], axis=1).astype(np.uint8))
    expect_array(pd, "i32", VTK_INT, 1, (i * i * 1000 - 5000000).astype(np.int32))
    expect_array(pd, "rep", VTK_DOUBLE, 2, np.stack([i * 0.5, -i * 0.25], axis=1))
    names = [pd.GetPointData().GetArrayName(j)
             for j in range(pd.GetPointData().GetNumberOfArrays())]
    check(names == ["f64", "nrm", "f32", "u8", "i32", "rep"],
          f"{path}: array names/order {names}")
    n = pd.GetPointData().GetNormals()
    check(n is not None and n.GetName() == "nrm", f"{path}: active normals is nrm")
    s = pd.GetPointData().GetScalars()
    check(s is not None and s.GetName() == "f32", f"{path}: active scalars is f32")

    off, con = cells(pd.GetLines())
    check(off.tolist() == [0, NPTS] and con.tolist() == list(range(NPTS)),
          f"{path}: one polyline through all points in order")
    off, con = cells(pd.GetVerts())
    check(off.tolist() == list(range(12)) and con.tolist() == list(range(0, 101, 10)),
          f"{path}: 11 vertex cells at every 10th point")
    off, con = cells(pd.GetPolys())
    check(off.tolist() == list(range(0, 31, 3)) and
          con.tolist() == [j + m for j in range(10) for m in range(3)],
          f"{path}: 10 triangles (i, i+1, i+2)")
    off, con = cells(pd.GetStrips())
    check(off.tolist() == [0, 20] and con.tolist() == list(range(20)),
          f"{path}: one strip 0..19")


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    d = sys.argv[1]
    for name, comp in [("sample_none", None), ("sample_zlib", "vtkZLibDataCompressor"),
                       ("sample_lz4", "vtkLZ4DataCompressor"),
                       ("sample_lzma", "vtkLZMADataCompressor"),
                       ("sample_zlib9", "vtkZLibDataCompressor"),
                       ("sample_lz4_1", "vtkLZ4DataCompressor"),
                       ("overwrite", "vtkLZ4DataCompressor"),
                       ("after_failure", None)]:
        check_sample(os.path.join(d, name + ".vtp"), comp)
    check_sample(os.path.join(d, "sample_f32.vtp"), "vtkZLibDataCompressor", f32_points=True)
    # Level 9 must not be larger than the default level (5) on the same data.
    z5 = os.path.getsize(os.path.join(d, "sample_zlib.vtp"))
    z9 = os.path.getsize(os.path.join(d, "sample_zlib9.vtp"))
    check(z9 <= z5, f"zlib level 9 ({z9} B) no larger than default ({z5} B)")

    # Failures left nothing behind: no temporaries, no partial files, and the
    # directory that stood at the target path is still a directory.
    left = [f for f in os.listdir(d) if ".tmp." in f]
    check(not left, f"no temporaries left behind: {left}")
    for f in ("bad_cells.vtp", "lvl.vtp", "cmp.vtp", "null.vtp"):
        check(not os.path.exists(os.path.join(d, f)), f"{f} was not created")
    empty = read(os.path.join(d, "nopoints.vtp"))
    check(empty.GetNumberOfPoints() == 0 and empty.GetNumberOfCells() == 0,
          "a poly without points: an empty polydata VTK reads")
    check(os.path.isdir(os.path.join(d, "isdir.vtp")), "isdir.vtp is still a directory")

    # The peer: VTK's tube filter (6 sides, sliding normals) on 50 points,
    # written with the writer's defaults (base64, zlib).
    line = read(os.path.join(d, "peer_line.vtp"))
    check(line.GetNumberOfPoints() == 50, "peer line: 50 points")
    off, con = cells(line.GetLines())
    check(off.tolist() == [0, 50] and con.tolist() == list(range(50)), "peer line: one polyline")
    i = np.arange(50)
    want = np.stack([i / 4.0, (i * i) / 64.0, (i * i * i) / 1024.0], axis=1)
    check(np.array_equal(vtk_to_numpy(line.GetPoints().GetData()), want), "peer line: points")
    h = header(os.path.join(d, "peer_line.vtp"))
    check('compressor="vtkZLibDataCompressor"' in h and 'encoding="base64"' in h,
          "peer line: VTK default format (zlib, base64)")
    tube = read(os.path.join(d, "peer_tube.vtp"))
    check(tube.GetNumberOfPoints() == 50 * 6, f"peer tube: {tube.GetNumberOfPoints()} points")
    check(tube.GetNumberOfStrips() == 6, f"peer tube: {tube.GetNumberOfStrips()} strips")
    nrm = tube.GetPointData().GetNormals()
    check(nrm is not None and nrm.GetNumberOfTuples() == 300, "peer tube: normals")
    if nrm is not None:
        lens = np.linalg.norm(vtk_to_numpy(nrm), axis=1)
        # vtkTubeFilter normalises in double then stores floats: 1e-6 is a
        # few float32 ulps.
        check(np.all(np.abs(lens - 1) < 1e-6), "peer tube: unit normals")

    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print("all read-back checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
