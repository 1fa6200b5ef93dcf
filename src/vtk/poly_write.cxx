// poly_write.cxx -- the .vtp writer behind frenetkit/vtk/poly_write.h: a
// poly's cells checked, its ranges primed, and the file written by
// vtkXMLPolyDataWriter into a temporary renamed over the target.

#include "frenetkit/vtk/poly_write.h"

#include "poly_internal.h"
#include "vtk_messages.h"

#include <vtkAbstractArray.h>
#include <vtkDataCompressor.h>
#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkInformationDoubleVectorKey.h>
#include <vtkInformationInformationVectorKey.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPolyDataWriter.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

using namespace fk_vtk_internal;

namespace {

// Check the cell arrays of one kind against the rules in the header.
bool check_cells(const fk_vtk_poly *p, int kind, std::string &why)
{
    vtkCellArray *ca = p->cells[kind];
    if (!ca)
        return true;
    vtkTypeInt64Array *off = ca->GetOffsetsArray64();
    vtkTypeInt64Array *con = ca->GetConnectivityArray64();
    const vtkIdType noff = off->GetNumberOfValues();
    const vtkIdType ncon = con->GetNumberOfValues();
    const vtkTypeInt64 *o = off->GetPointer(0);
    const vtkTypeInt64 *c = ncon > 0 ? con->GetPointer(0) : nullptr;
    const std::string k = kind_names[kind];
    if (o[0] != 0) {
        why = k + ": offsets[0] = " + std::to_string(o[0]) + ", must be 0";
        return false;
    }
    for (vtkIdType i = 1; i < noff; ++i)
        if (o[i] < o[i - 1]) {
            why = k + ": offsets decrease at index " + std::to_string(i) + " (" +
                  std::to_string(o[i - 1]) + " then " + std::to_string(o[i]) + ")";
            return false;
        }
    if (o[noff - 1] != ncon) {
        why = k + ": offsets[ncells] = " + std::to_string(o[noff - 1]) +
              ", must equal nconn = " + std::to_string(ncon);
        return false;
    }
    const vtkTypeInt64 np = static_cast<vtkTypeInt64>(p->npoints);
    for (vtkIdType i = 0; i < ncon; ++i)
        if (c[i] < 0 || c[i] >= np) {
            why = k + ": connectivity[" + std::to_string(i) + "] = " + std::to_string(c[i]) +
                  " is not a point id in [0, " + std::to_string(np) + ")";
            return false;
        }
    return true;
}

std::atomic<unsigned long> tmp_counter{0};

// Create a fresh, exclusively-owned temporary name next to path.
bool make_temp(const std::string &path, std::string &tmp, int &err)
{
    const long pid = static_cast<long>(getpid());
    for (int attempt = 0; attempt < 100; ++attempt) {
        // The name must end in an alphanumeric character: vtkXMLWriter strips
        // trailing non-alphanumerics from its FileName before opening it.
        tmp = path + ".tmp." + std::to_string(pid) + "." + std::to_string(tmp_counter++);
        int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0666);
        if (fd >= 0) {
            ::close(fd);
            return true;
        }
        if (errno != EEXIST) {
            err = errno;
            return false;
        }
    }
    err = EEXIST;
    return false;
}

// vtkXMLWriter stores each array's range (RangeMin/RangeMax), and VTK's own
// range computation is the slowest part of writing a large file (measured:
// 40% of `analyze -n 1000000`, 28% in the per-component ranges). Compute
// those here in one plain pass and put them in the array's range cache (the
// PER_COMPONENT keys vtkDataArray::GetRange reads, cleared by any later
// Modified()), so the writer finds them ready. The magnitude range of
// vectors is left to VTK: its cache key (L2_NORM_RANGE) would be written
// into the file as an InformationKey element.
template <typename T>
void prime_range(vtkDataArray *a, const T *v)
{
    const vtkIdType n = a->GetNumberOfTuples();
    const int nc = a->GetNumberOfComponents();
    if (n == 0)
        return;
    std::vector<double> lo(static_cast<size_t>(nc), std::numeric_limits<double>::infinity());
    std::vector<double> hi(static_cast<size_t>(nc), -std::numeric_limits<double>::infinity());
    for (vtkIdType i = 0; i < n; ++i) {
        for (int c = 0; c < nc; ++c) {
            const double x = static_cast<double>(v[i * nc + c]);
            if (x < lo[static_cast<size_t>(c)]) lo[static_cast<size_t>(c)] = x;
            if (x > hi[static_cast<size_t>(c)]) hi[static_cast<size_t>(c)] = x;
        }
    }
    for (int c = 0; c < nc; ++c)
        if (!(lo[static_cast<size_t>(c)] <= hi[static_cast<size_t>(c)]))
            return; // NaN everywhere in a component: leave it to VTK
    vtkInformation *info = a->GetInformation();
    vtkNew<vtkInformationVector> per;
    per->SetNumberOfInformationObjects(nc);
    for (int c = 0; c < nc; ++c) {
        const double r[2] = {lo[static_cast<size_t>(c)], hi[static_cast<size_t>(c)]};
        per->GetInformationObject(c)->Set(vtkDataArray::COMPONENT_RANGE(), r, 2);
    }
    info->Set(vtkAbstractArray::PER_COMPONENT(), per);
}

void prime_range(vtkDataArray *a)
{
    if (!a)
        return;
    switch (a->GetDataType()) {
    case VTK_DOUBLE: prime_range(a, static_cast<const double *>(a->GetVoidPointer(0))); break;
    case VTK_FLOAT: prime_range(a, static_cast<const float *>(a->GetVoidPointer(0))); break;
    case VTK_UNSIGNED_CHAR:
        prime_range(a, static_cast<const unsigned char *>(a->GetVoidPointer(0)));
        break;
    default: break; // VTK computes the others itself
    }
}

void prime_ranges(vtkPolyData *pd)
{
    if (pd->GetPoints())
        prime_range(pd->GetPoints()->GetData());
    vtkPointData *pointdata = pd->GetPointData();
    for (int i = 0; i < pointdata->GetNumberOfArrays(); ++i)
        prime_range(pointdata->GetArray(i));
}

} // namespace

extern "C" {

fk_vtk_status fk_vtk_poly_write(const fk_vtk_poly *p, const char *path, fk_vtk_compression c,
                                int level)
{
    const char *fn = "fk_vtk_poly_write";
    if (!p)
        return FK_VTK_EINVAL;
    std::string tmp; // non-empty once the temporary exists on disk
    try {
        if (!path || !*path)
            return set_status(p, FK_VTK_EINVAL, std::string(fn) + ": path is NULL or empty");
        const std::string P = path;
        const std::string where = std::string(fn) + " " + quoted(path) + ": ";
        if (static_cast<int>(c) < FK_VTK_NONE || static_cast<int>(c) > FK_VTK_LZMA)
            return set_status(p, FK_VTK_EINVAL,
                              where + "unknown compression " + std::to_string(static_cast<int>(c)));
        if (level > 9)
            return set_status(p, FK_VTK_EINVAL,
                              where + "compression level " + std::to_string(level) +
                                  " is out of range (1..9, or <= 0 for the default)");
        // No points (then no arrays, which need points first, and no cells,
        // whose indices check_cells holds below 0 points) is an empty
        // polydata: a rotation curve without any rotation (rotation_files.h).
        // It still gets its (empty) Points element, which readers expect.
        if (p->npoints == 0 && !p->pd->GetPoints()) {
            vtkNew<vtkPoints> none;
            none->SetDataType(VTK_DOUBLE);
            p->pd->SetPoints(none);
        }
        for (int k = 0; k < 4; ++k) {
            std::string why;
            if (!check_cells(p, k, why))
                return set_status(p, FK_VTK_EINVAL, where + "invalid cells: " + why);
        }

        vtkNew<vtkXMLPolyDataWriter> w;
        vtkNew<ErrorCatcher> catcher;
        catcher->watch(w);
        w->SetInputData(p->pd);
        w->SetDataModeToAppended();
        w->EncodeAppendedDataOff(); // raw bytes: base64 would add 1/3 and cost time
        w->SetHeaderTypeToUInt64(); // blocks/arrays beyond 4 GiB stay representable
        w->SetIdTypeToInt64();
        switch (c) {
        case FK_VTK_NONE: w->SetCompressorTypeToNone(); break;
        case FK_VTK_ZLIB: w->SetCompressorTypeToZLib(); break;
        case FK_VTK_LZ4: w->SetCompressorTypeToLZ4(); break;
        default: w->SetCompressorTypeToLZMA(); break;
        }
        if (c != FK_VTK_NONE && level > 0)
            w->SetCompressionLevel(level);
        catcher->watch(w->GetCompressor());

        int err = 0;
        if (!make_temp(P, tmp, err)) {
            tmp.clear();
            return set_status(p, FK_VTK_EIO,
                              where + "cannot create a temporary file next to it: " +
                                  std::strerror(err));
        }
        w->SetFileName(tmp.c_str());
        prime_ranges(p->pd);
        errno = 0;
        const int wrote = w->Write();
        const int saved_errno = errno;
        const unsigned long code = w->GetErrorCode();
        if (!wrote || code != vtkErrorCode::NoError || !catcher->errors.empty()) {
            std::string msg = where + "writing the temporary " + quoted(tmp.c_str()) + " failed";
            fk_vtk_status s = FK_VTK_EVTK;
            // vtkErrorCode holds either a system errno (below FirstVTKErrorCode,
            // from GetLastSystemError) or one of VTK's own codes.
            const bool sys = code > 0 && code < vtkErrorCode::FirstVTKErrorCode;
            if (sys || code == vtkErrorCode::OutOfDiskSpaceError ||
                code == vtkErrorCode::CannotOpenFileError) {
                s = FK_VTK_EIO;
                msg += ": ";
                msg += sys
                           ? std::strerror(static_cast<int>(code))
                           : vtkErrorCode::GetStringFromErrorCode(code);
            } else if (saved_errno == ENOSPC || saved_errno == EIO || saved_errno == EDQUOT) {
                s = FK_VTK_EIO;
                msg += std::string(": ") + std::strerror(saved_errno);
            } else if (code != vtkErrorCode::NoError) {
                msg += std::string(": ") + vtkErrorCode::GetStringFromErrorCode(code);
            }
            if (!catcher->errors.empty())
                msg += " (VTK: " + catcher->errors + ")";
            ::unlink(tmp.c_str());
            return set_status(p, s, msg);
        }
        if (std::rename(tmp.c_str(), path) != 0) {
            const int e = errno;
            ::unlink(tmp.c_str());
            return set_status(p, FK_VTK_EIO,
                              where + "cannot rename the temporary " + quoted(tmp.c_str()) +
                                  " over it: " + std::strerror(e));
        }
        return ok(p);
    } catch (...) {
        if (!tmp.empty())
            ::unlink(tmp.c_str());
        report_exception(p, fn);
        return p->status;
    }
}

fk_vtk_status fk_vtk_compression_parse(const char *s, fk_vtk_compression *out)
{
    if (!s || !out)
        return FK_VTK_EINVAL;
    static const struct {
        const char *name;
        fk_vtk_compression c;
    } table[] = {{"none", FK_VTK_NONE}, {"zlib", FK_VTK_ZLIB}, {"lz4", FK_VTK_LZ4},
                 {"lzma", FK_VTK_LZMA}};
    for (const auto &e : table)
        if (std::strcmp(s, e.name) == 0) {
            *out = e.c;
            return FK_VTK_OK;
        }
    return FK_VTK_EPARSE;
}

const char *fk_vtk_compression_name(fk_vtk_compression c)
{
    switch (c) {
    case FK_VTK_NONE: return "none";
    case FK_VTK_ZLIB: return "zlib";
    case FK_VTK_LZ4: return "lz4";
    case FK_VTK_LZMA: return "lzma";
    }
    return "unknown";
}

} // extern "C"
