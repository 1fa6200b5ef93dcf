// vtk_peer.cxx -- "VTK alone" (vtk_peer.h): the polyline, vtkTubeFilter and
// vtkXMLPolyDataWriter as a VTK user would drive them, for the benchmark's
// figure (4). It lives here, not in frenetkit_vtk, because only the
// benchmark (and the test that keeps it honest) uses it.

#include "vtk_peer.h"

#include "vtk_messages.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTubeFilter.h>
#include <vtkXMLPolyDataWriter.h>

#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <string>

using fk_vtk_internal::ErrorCatcher;
using fk_vtk_internal::quoted;

namespace {

void copy_err(char *err, size_t errlen, const char *msg) noexcept
{
    if (!err || errlen == 0)
        return;
    size_t len = std::strlen(msg);
    size_t n = len < errlen - 1 ? len : errlen - 1;
    std::memcpy(err, msg, n);
    err[n] = '\0';
}

void copy_err(char *err, size_t errlen, const std::string &msg) noexcept
{
    copy_err(err, errlen, msg.c_str());
}

} // namespace

extern "C" {

int fk_vtk_peer_tube_and_write(const double *xyz, size_t n, double radius, int sides,
                               const char *tube_path, const char *line_path, char *err,
                               size_t errlen)
{
    const char *fn = "fk_vtk_peer_tube_and_write";
    copy_err(err, errlen, "");
    try {
        if (!xyz || n < 2) {
            copy_err(err, errlen, std::string(fn) + ": need xyz != NULL and n >= 2");
            return 1;
        }
        if (!(radius > 0) || sides < 3) {
            copy_err(err, errlen, std::string(fn) + ": need radius > 0 and sides >= 3");
            return 1;
        }
        if (n > std::numeric_limits<size_t>::max() / (3 * sizeof(double))) {
            copy_err(err, errlen, std::string(fn) + ": too many points");
            return 1;
        }
        vtkNew<ErrorCatcher> catcher;
        const vtkIdType nn = static_cast<vtkIdType>(n);

        // The polyline, as a VTK user holding their points in a C array would
        // build it: one copy into vtkPoints, one polyline cell 0..n-1.
        // (malloc + SetArray rather than SetNumberOfTuples: VTK's allocator
        // aborts on failure in some builds; see make_array in src/vtk/poly.cxx.)
        vtkNew<vtkDoubleArray> coords;
        coords->SetNumberOfComponents(3);
        double *mem = static_cast<double *>(std::malloc(3 * n * sizeof(double)));
        if (!mem) {
            copy_err(err, errlen, std::string(fn) + ": cannot allocate the points");
            return 1;
        }
        std::memcpy(mem, xyz, 3 * n * sizeof(double));
        coords->SetArray(mem, 3 * nn, 0, vtkDoubleArray::VTK_DATA_ARRAY_FREE);
        vtkNew<vtkPoints> pts;
        pts->SetData(coords);
        vtkNew<vtkCellArray> lines;
        lines->AllocateExact(1, nn);
        lines->InsertNextCell(nn);
        for (vtkIdType i = 0; i < nn; ++i)
            lines->InsertCellPoint(i);
        vtkNew<vtkPolyData> line;
        line->SetPoints(pts);
        line->SetLines(lines);

        if (line_path) {
            vtkNew<vtkXMLPolyDataWriter> w; // all defaults: that is the point
            catcher->watch(w);
            w->SetInputData(line);
            w->SetFileName(line_path);
            if (!w->Write() || w->GetErrorCode() != vtkErrorCode::NoError ||
                !catcher->errors.empty()) {
                copy_err(err, errlen,
                         std::string(fn) + ": writing " + quoted(line_path) + " failed: " +
                             (catcher->errors.empty()
                                  ? vtkErrorCode::GetStringFromErrorCode(w->GetErrorCode())
                                  : catcher->errors));
                return 1;
            }
        }
        if (tube_path) {
            vtkNew<vtkTubeFilter> tube;
            catcher->watch(tube);
            tube->SetInputData(line);
            tube->SetRadius(radius);
            tube->SetNumberOfSides(sides);
            tube->Update();
            vtkPolyData *out = tube->GetOutput();
            if (!catcher->errors.empty() || !out || out->GetNumberOfPoints() == 0) {
                copy_err(err, errlen,
                         std::string(fn) + ": vtkTubeFilter failed" +
                             (catcher->errors.empty() ? std::string(" (empty output)")
                                                      : ": " + catcher->errors));
                return 1;
            }
            vtkNew<vtkXMLPolyDataWriter> w;
            catcher->watch(w);
            w->SetInputData(out);
            w->SetFileName(tube_path);
            if (!w->Write() || w->GetErrorCode() != vtkErrorCode::NoError ||
                !catcher->errors.empty()) {
                copy_err(err, errlen,
                         std::string(fn) + ": writing " + quoted(tube_path) + " failed: " +
                             (catcher->errors.empty()
                                  ? vtkErrorCode::GetStringFromErrorCode(w->GetErrorCode())
                                  : catcher->errors));
                return 1;
            }
        }
        return 0;
    } catch (const std::bad_alloc &) {
        copy_err(err, errlen, "fk_vtk_peer_tube_and_write: out of memory");
        return 1;
    } catch (...) {
        copy_err(err, errlen, "fk_vtk_peer_tube_and_write: internal error");
        return 1;
    }
}

} // extern "C"
