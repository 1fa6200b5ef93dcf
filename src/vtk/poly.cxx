// poly.cxx -- the polydata builder behind frenetkit/vtk/poly.h: a poly's
// points, point arrays, cells and active attributes, allocated in VTK's own
// arrays for the caller to fill in place; and the status every call leaves.
// Writing is poly_write.cxx, reading back poly_read.cxx; what the three
// share is poly_internal.h.

#include "poly_internal.h"

#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <limits>
#include <new>
#include <string>
#include <type_traits>

#include <sys/mman.h>

using namespace fk_vtk_internal;

namespace {

// set_status that cannot throw: used from catch blocks.
void set_status_nothrow(const fk_vtk_poly *p, fk_vtk_status s, const char *msg) noexcept
{
    p->status = s;
    try {
        p->message = msg;
    } catch (...) {
        p->message.clear(); // assignment to a cleared string cannot fail
    }
}

} // namespace

namespace fk_vtk_internal {

fk_vtk_status set_status(const fk_vtk_poly *p, fk_vtk_status s, const std::string &msg)
{
    p->status = s;
    p->message = msg;
    return s;
}

fk_vtk_status ok(const fk_vtk_poly *p)
{
    p->status = FK_VTK_OK;
    p->message.clear();
    return FK_VTK_OK;
}

void report_exception(const fk_vtk_poly *p, const char *fn) noexcept
{
    if (!p)
        return;
    char buf[256];
    try {
        throw;
    } catch (const std::bad_alloc &) {
        std::snprintf(buf, sizeof buf, "%s: out of memory", fn);
        set_status_nothrow(p, FK_VTK_ENOMEM, buf);
    } catch (const std::exception &e) {
        std::snprintf(buf, sizeof buf, "%s: internal error: %s", fn, e.what());
        set_status_nothrow(p, FK_VTK_EINTERNAL, buf);
    } catch (...) {
        std::snprintf(buf, sizeof buf, "%s: internal error (unknown exception)", fn);
        set_status_nothrow(p, FK_VTK_EINTERNAL, buf);
    }
}

} // namespace fk_vtk_internal

namespace {

// malloc for the large buffers, in transparent huge pages where Linux has
// them: first touching fresh memory is the largest single cost of writing a
// 10^6-sample analysis on a virtual machine (measured: 30% of the run, 4 KiB
// page faults at ~10 us each), and 2 MiB pages take ~500 times fewer faults.
// The memory is free()-able either way.
void *alloc_large(size_t bytes)
{
#if defined(MADV_HUGEPAGE)
    const size_t huge = size_t(2) << 20;
    if (bytes >= 2 * huge) {
        void *mem = nullptr;
        if (posix_memalign(&mem, huge, bytes) != 0)
            return nullptr;
        (void)madvise(mem, bytes, MADV_HUGEPAGE); // advice only: fine if refused
        return mem;
    }
#endif
    return std::malloc(bytes);
}

// Allocate `ntuples` tuples of `ncomp` components in a fresh VTK array.
// Returns nullptr (with status set) on failure.
//
// The memory comes from malloc and is handed to VTK with SetArray (VTK frees
// it with free()), NOT from VTK's own allocator: VTK's vtkGenericDataArray
// calls abort() when an allocation fails in a build without NDEBUG (Debian's
// ParaView 5.11 VTK is such a build) and throws std::bad_alloc otherwise;
// neither is a report the caller can act on.
template <class ArrayT>
vtkSmartPointer<ArrayT> make_array(const fk_vtk_poly *p, const char *fn, const std::string &what,
                                   size_t ntuples, int ncomp)
{
    using V = typename ArrayT::ValueType;
    if (ncomp < 1) {
        set_status(p, FK_VTK_EINVAL, std::string(fn) + ": " + what + ": ncomp must be >= 1, got " +
                                         std::to_string(ncomp));
        return nullptr;
    }
    // vtkIdType (signed 64-bit) counts values, size_t counts bytes: both must
    // hold ntuples * ncomp (* sizeof(V)).
    size_t max_values = static_cast<size_t>(std::numeric_limits<vtkIdType>::max());
    if (max_values > std::numeric_limits<size_t>::max() / sizeof(V))
        max_values = std::numeric_limits<size_t>::max() / sizeof(V);
    if (ntuples > max_values / static_cast<size_t>(ncomp)) {
        set_status(p, FK_VTK_EINVAL, std::string(fn) + ": " + what + ": " +
                                         std::to_string(ntuples) + " x " + std::to_string(ncomp) +
                                         " values is too many");
        return nullptr;
    }
    const size_t nvalues = ntuples * static_cast<size_t>(ncomp);
    vtkSmartPointer<ArrayT> a = vtkSmartPointer<ArrayT>::New();
    a->SetNumberOfComponents(ncomp);
    if (nvalues == 0)
        return a;
    V *mem = static_cast<V *>(alloc_large(nvalues * sizeof(V)));
    if (!mem) {
        set_status(p, FK_VTK_ENOMEM, std::string(fn) + ": " + what + ": cannot allocate " +
                                         std::to_string(ntuples) + " x " + std::to_string(ncomp) +
                                         " values (" + std::to_string(nvalues * sizeof(V)) +
                                         " bytes)");
        return nullptr;
    }
    // From here VTK owns mem (save = 0: free it with free() when done).
    a->SetArray(mem, static_cast<vtkIdType>(nvalues), 0, ArrayT::VTK_DATA_ARRAY_FREE);
    return a;
}

bool valid_name(const char *name, std::string &why)
{
    if (!name) {
        why = "name is NULL";
        return false;
    }
    size_t len = std::strlen(name);
    if (len == 0) {
        why = "name is empty";
        return false;
    }
    if (len > 255) {
        why = "name is longer than 255 bytes";
        return false;
    }
    for (size_t i = 0; i < len; ++i) {
        unsigned char ch = static_cast<unsigned char>(name[i]);
        if (ch < 0x20 || ch == 0x7f || ch == '"' || ch == '&' || ch == '<' || ch == '>') {
            why = "name contains a control character or one of \" & < >";
            return false;
        }
    }
    return true;
}

template <class ArrayT, class T>
T *poly_points(fk_vtk_poly *p, size_t n, int vtk_type, const char *fn) noexcept
{
    if (!p)
        return nullptr;
    try {
        if (n == 0)
            return set_status(p, FK_VTK_EINVAL, std::string(fn) + ": n must be >= 1"), nullptr;
        if (!p->arrays.empty() && n != p->npoints)
            return set_status(p, FK_VTK_EINVAL,
                              std::string(fn) + ": point arrays exist for " +
                                  std::to_string(p->npoints) + " points, cannot change to " +
                                  std::to_string(n) + " (create a new poly)"),
                   nullptr;
        vtkSmartPointer<ArrayT> a = make_array<ArrayT>(p, fn, "points", n, 3);
        if (!a)
            return nullptr;
        vtkNew<vtkPoints> pts;
        pts->SetDataType(vtk_type);
        pts->SetData(a); // shares a: no copy
        p->pd->SetPoints(pts);
        p->npoints = n;
        ok(p);
        return a->GetPointer(0);
    } catch (...) {
        report_exception(p, fn);
        return nullptr;
    }
}

template <class ArrayT, class T>
T *poly_array(fk_vtk_poly *p, const char *name, int ncomp, const char *fn) noexcept
{
    if (!p)
        return nullptr;
    try {
        std::string why;
        if (!valid_name(name, why))
            return set_status(p, FK_VTK_EINVAL, std::string(fn) + ": " + why), nullptr;
        if (p->npoints == 0)
            return set_status(p, FK_VTK_EINVAL,
                              std::string(fn) + ": array " + quoted(name) +
                                  ": allocate the points first (they fix the tuple count)"),
                   nullptr;
        vtkSmartPointer<ArrayT> a =
            make_array<ArrayT>(p, fn, "array " + quoted(name), p->npoints, ncomp);
        if (!a)
            return nullptr;
        a->SetName(name);
        vtkPointData *pdat = p->pd->GetPointData();
        size_t i = 0;
        while (i < p->arrays.size() && p->arrays[i].name != name)
            ++i;
        if (i < p->arrays.size()) {
            // Replace in place, keeping the creation order of the arrays.
            // RemoveArray would drop the active-attribute role anyway; we
            // rebuild the vtkPointData in order so the file order is stable.
            // The other arrays keep their Normals/Scalars roles.
            std::string normals, scalars;
            if (vtkDataArray *d = pdat->GetNormals())
                if (d->GetName() && p->arrays[i].name != d->GetName())
                    normals = d->GetName();
            if (vtkDataArray *d = pdat->GetScalars())
                if (d->GetName() && p->arrays[i].name != d->GetName())
                    scalars = d->GetName();
            p->arrays[i].array = a;
            pdat->Initialize();
            for (const Slot &s : p->arrays)
                pdat->AddArray(s.array);
            if (!normals.empty())
                pdat->SetActiveNormals(normals.c_str());
            if (!scalars.empty())
                pdat->SetActiveScalars(scalars.c_str());
        } else {
            p->arrays.push_back(Slot{name, a});
            pdat->AddArray(a);
        }
        ok(p);
        return a->GetPointer(0);
    } catch (...) {
        report_exception(p, fn);
        return nullptr;
    }
}

int find_array(const fk_vtk_poly *p, const char *name)
{
    for (size_t i = 0; i < p->arrays.size(); ++i)
        if (p->arrays[i].name == name)
            return static_cast<int>(i);
    return -1;
}

// The two active attributes a caller may set, and what each array must be.
struct Role {
    const char *fn;          // the public function, for messages
    const char *as;          // "normals" / "scalars", for messages
    int (vtkDataSetAttributes::*activate)(const char *name);
    int min_ncomp, max_ncomp;
    bool real_only;          // f64 or f32 only
    const char *rule;        // the message when the array does not fit
};

const Role normals_role = {"fk_vtk_poly_set_normals", "normals",
                           &vtkDataSetAttributes::SetActiveNormals, 3, 3, true,
                           " must be f64 or f32 with 3 components"};
const Role scalars_role = {"fk_vtk_poly_set_scalars", "scalars",
                           &vtkDataSetAttributes::SetActiveScalars, 1, 4, false,
                           " has more than 4 components"};

// fk_vtk_poly_set_normals and _set_scalars: one check, one activation.
int set_active(fk_vtk_poly *p, const char *name, const Role &role) noexcept
{
    const char *fn = role.fn;
    if (!p)
        return FK_VTK_EINVAL;
    try {
        int i = name ? find_array(p, name) : -1;
        if (i < 0)
            return set_status(p, FK_VTK_EINVAL,
                              std::string(fn) + ": no point array named " + quoted(name));
        vtkDataArray *a = p->arrays[static_cast<size_t>(i)].array;
        const int nc = a->GetNumberOfComponents();
        const int t = a->GetDataType();
        if (nc < role.min_ncomp || nc > role.max_ncomp ||
            (role.real_only && t != VTK_DOUBLE && t != VTK_FLOAT))
            return set_status(p, FK_VTK_EINVAL,
                              std::string(fn) + ": array " + quoted(name) + role.rule);
        if ((p->pd->GetPointData()->*role.activate)(name) < 0)
            return set_status(p, FK_VTK_EVTK,
                              std::string(fn) + ": VTK refused " + quoted(name) + " as " +
                                  role.as);
        return ok(p);
    } catch (...) {
        report_exception(p, fn);
        return p->status;
    }
}

} // namespace

extern "C" {

fk_vtk_poly *fk_vtk_poly_create(void)
{
    try {
        fk_vtk_poly *p = new fk_vtk_poly;
        try {
            p->pd = vtkSmartPointer<vtkPolyData>::New();
        } catch (...) {
            delete p;
            return nullptr;
        }
        return p;
    } catch (...) {
        return nullptr;
    }
}

void fk_vtk_poly_free(fk_vtk_poly *p)
{
    try {
        delete p;
    } catch (...) {
        // Destructors of VTK smart pointers do not throw; nothing to report.
    }
}

double *fk_vtk_poly_points(fk_vtk_poly *p, size_t n)
{
    return poly_points<vtkDoubleArray, double>(p, n, VTK_DOUBLE, "fk_vtk_poly_points");
}

float *fk_vtk_poly_points_f32(fk_vtk_poly *p, size_t n)
{
    return poly_points<vtkFloatArray, float>(p, n, VTK_FLOAT, "fk_vtk_poly_points_f32");
}

size_t fk_vtk_poly_npoints(const fk_vtk_poly *p)
{
    return p ? p->npoints : 0;
}

double *fk_vtk_poly_array_f64(fk_vtk_poly *p, const char *name, int ncomp)
{
    return poly_array<vtkDoubleArray, double>(p, name, ncomp, "fk_vtk_poly_array_f64");
}

float *fk_vtk_poly_array_f32(fk_vtk_poly *p, const char *name, int ncomp)
{
    return poly_array<vtkFloatArray, float>(p, name, ncomp, "fk_vtk_poly_array_f32");
}

unsigned char *fk_vtk_poly_array_u8(fk_vtk_poly *p, const char *name, int ncomp)
{
    return poly_array<vtkUnsignedCharArray, unsigned char>(p, name, ncomp,
                                                           "fk_vtk_poly_array_u8");
}

int32_t *fk_vtk_poly_array_i32(fk_vtk_poly *p, const char *name, int ncomp)
{
    // vtkTypeInt32 is int on every VTK platform, as is int32_t here.
    static_assert(std::is_same<vtkTypeInt32, int32_t>::value, "int32_t is not vtkTypeInt32");
    return poly_array<vtkTypeInt32Array, int32_t>(p, name, ncomp, "fk_vtk_poly_array_i32");
}

int fk_vtk_poly_cells(fk_vtk_poly *p, fk_vtk_cell_kind kind, size_t ncells, size_t nconn,
                      int64_t **offsets, int64_t **connectivity)
{
    const char *fn = "fk_vtk_poly_cells";
    if (offsets)
        *offsets = nullptr;
    if (connectivity)
        *connectivity = nullptr;
    if (!p)
        return FK_VTK_EINVAL;
    try {
        if (!offsets || !connectivity)
            return set_status(p, FK_VTK_EINVAL, std::string(fn) + ": offsets/connectivity is NULL");
        const int k = static_cast<int>(kind);
        if (k < 0 || k > 3)
            return set_status(p, FK_VTK_EINVAL,
                              std::string(fn) + ": unknown cell kind " + std::to_string(k));
        if (ncells == 0) {
            if (nconn != 0)
                return set_status(p, FK_VTK_EINVAL,
                                  std::string(fn) + ": " + kind_names[k] +
                                      ": ncells = 0 requires nconn = 0");
            p->cells[k] = nullptr;
        } else {
            const size_t vmax = static_cast<size_t>(std::numeric_limits<vtkIdType>::max());
            if (ncells >= vmax || nconn >= vmax)
                return set_status(p, FK_VTK_EINVAL,
                                  std::string(fn) + ": " + kind_names[k] + ": too many cells");
            const std::string what = std::string(kind_names[k]);
            vtkSmartPointer<vtkTypeInt64Array> off =
                make_array<vtkTypeInt64Array>(p, fn, what + " offsets", ncells + 1, 1);
            if (!off)
                return p->status;
            vtkSmartPointer<vtkTypeInt64Array> con;
            if (nconn > 0) {
                con = make_array<vtkTypeInt64Array>(p, fn, what + " connectivity", nconn, 1);
                if (!con)
                    return p->status;
            } else {
                con = vtkSmartPointer<vtkTypeInt64Array>::New();
            }
            vtkSmartPointer<vtkCellArray> ca = vtkSmartPointer<vtkCellArray>::New();
            ca->SetData(off, con); // ArrayType64 = vtkTypeInt64Array: used as is, no copy
            if (ca->GetOffsetsArray64() != off.GetPointer() ||
                ca->GetConnectivityArray64() != con.GetPointer())
                return set_status(p, FK_VTK_EINTERNAL,
                                  std::string(fn) + ": VTK copied the cell arrays");
            p->cells[k] = ca;
            *offsets = reinterpret_cast<int64_t *>(off->GetPointer(0));
            *connectivity = nconn > 0 ? reinterpret_cast<int64_t *>(con->GetPointer(0)) : nullptr;
        }
        // An empty vtkCellArray rather than nullptr: every VTK consumer copes
        // with an empty one.
        vtkSmartPointer<vtkCellArray> ca = p->cells[k];
        if (!ca)
            ca = vtkSmartPointer<vtkCellArray>::New();
        switch (k) {
        case FK_VTK_VERTS: p->pd->SetVerts(ca); break;
        case FK_VTK_LINES: p->pd->SetLines(ca); break;
        case FK_VTK_STRIPS: p->pd->SetStrips(ca); break;
        default: p->pd->SetPolys(ca); break;
        }
        return ok(p);
    } catch (...) {
        if (offsets)
            *offsets = nullptr;
        if (connectivity)
            *connectivity = nullptr;
        report_exception(p, fn);
        return p->status;
    }
}

int fk_vtk_poly_set_normals(fk_vtk_poly *p, const char *name)
{
    return set_active(p, name, normals_role);
}

int fk_vtk_poly_set_scalars(fk_vtk_poly *p, const char *name)
{
    return set_active(p, name, scalars_role);
}

fk_vtk_status fk_vtk_poly_status(const fk_vtk_poly *p)
{
    return p ? p->status : FK_VTK_EINVAL;
}

const char *fk_vtk_poly_error(const fk_vtk_poly *p)
{
    return p ? p->message.c_str() : "fk_vtk_poly handle is NULL";
}

const char *fk_vtk_status_str(fk_vtk_status s)
{
    switch (s) {
    case FK_VTK_OK: return "success";
    case FK_VTK_EINVAL: return "invalid argument";
    case FK_VTK_ENOMEM: return "out of memory";
    case FK_VTK_EIO: return "input/output error";
    case FK_VTK_EVTK: return "VTK error";
    case FK_VTK_EPARSE: return "unrecognised name";
    case FK_VTK_EINTERNAL: return "internal error";
    }
    return "unknown fk_vtk_status";
}

} // extern "C"
