// poly.cxx -- the VTK adapter behind frenetkit/vtk/poly.h.
//
// Every extern "C" function body is wrapped in a try/catch that turns any
// C++ exception into a status (std::bad_alloc -> FK_VTK_ENOMEM, anything
// else -> FK_VTK_EINTERNAL); nothing is allowed to unwind into C.
//
// VTK reports most failures through vtkErrorMacro, which prints to the
// vtkOutputWindow unless the object has an ErrorEvent observer. We attach a
// small observer (ErrorCatcher) to every VTK object we drive so that the text
// ends up in the poly's message and not on the user's stderr.

#include "frenetkit/vtk/poly.h"

#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDataCompressor.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFloatArray.h>
#include <vtkInformation.h>
#include <vtkInformationDoubleVectorKey.h>
#include <vtkInformationInformationVectorKey.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTubeFilter.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <string>
#include <type_traits>
#include <vector>

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

// The C side sees int64_t / int32_t; VTK stores vtkTypeInt64 / vtkTypeInt32.
// They are the same width and signedness (two's complement fixed-width
// types), which is what makes handing out VTK's own buffers legitimate.
static_assert(sizeof(vtkTypeInt64) == sizeof(int64_t), "vtkTypeInt64 is not 64-bit");
static_assert(sizeof(vtkTypeInt32) == sizeof(int32_t), "vtkTypeInt32 is not 32-bit");
static_assert(std::numeric_limits<vtkTypeInt64>::is_signed, "vtkTypeInt64 unsigned");
static_assert(sizeof(vtkIdType) == 8, "frenetkit needs VTK built with 64-bit ids");

namespace {

// Collects the text of VTK ErrorEvent / WarningEvent on the objects it
// observes. VTK formats it as "ERROR: In <file>, line <n>\n<class> (<ptr>):
// <text>\n\n"; we keep only <text>, which is what a user can act on.
class ErrorCatcher : public vtkCommand {
public:
    static ErrorCatcher *New() { return new ErrorCatcher; }
    void Execute(vtkObject *, unsigned long event, void *calldata) override
    {
        std::string msg = calldata ? static_cast<const char *>(calldata) : "";
        std::size_t nl = msg.find('\n');
        if (msg.rfind("ERROR: In ", 0) == 0 || msg.rfind("Warning: In ", 0) == 0) {
            if (nl != std::string::npos)
                msg.erase(0, nl + 1);
            std::size_t colon = msg.find("): ");
            if (colon != std::string::npos && colon < 80)
                msg.erase(0, colon + 3);
        }
        while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' '))
            msg.pop_back();
        if (event == vtkCommand::ErrorEvent) {
            if (!errors.empty())
                errors += "; ";
            errors += msg;
        } else {
            if (!warnings.empty())
                warnings += "; ";
            warnings += msg;
        }
    }
    void watch(vtkObject *o)
    {
        if (o) {
            o->AddObserver(vtkCommand::ErrorEvent, this);
            o->AddObserver(vtkCommand::WarningEvent, this);
        }
    }
    std::string errors, warnings;
};

// One appended point-data array: the VTK array plus its name.
struct Slot {
    std::string name;
    vtkSmartPointer<vtkDataArray> array;
};

const char *const kind_names[4] = {"verts", "lines", "strips", "polys"};

} // namespace

struct fk_vtk_poly {
    vtkSmartPointer<vtkPolyData> pd;
    std::vector<Slot> arrays;          // creation order (also VTK's order)
    size_t npoints = 0;                // 0: no points yet
    vtkSmartPointer<vtkCellArray> cells[4];
    // "mutable": fk_vtk_poly_write takes a const poly but reports through it.
    mutable fk_vtk_status status = FK_VTK_OK;
    mutable std::string message;
};

namespace {

// Record the outcome of a call on p; returns s for chaining.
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

std::string quoted(const char *s)
{
    return std::string("'") + (s ? s : "(null)") + "'";
}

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

namespace {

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

} // extern "C"

namespace {

// The fk_vtk_type of a VTK array this adapter made, or -1 for any other.
int type_of(vtkDataArray *a)
{
    switch (a->GetDataType()) {
    case VTK_DOUBLE: return FK_VTK_F64;
    case VTK_FLOAT: return FK_VTK_F32;
    case VTK_UNSIGNED_CHAR: return FK_VTK_U8;
    case VTK_TYPE_INT32: return FK_VTK_I32;
    default: return -1;
    }
}

} // namespace

extern "C" {

int fk_vtk_poly_points_info(const fk_vtk_poly *p, fk_vtk_type *type, const void **data)
{
    const char *fn = "fk_vtk_poly_points_info";
    if (!p)
        return FK_VTK_EINVAL;
    try {
        vtkPoints *pts = p->pd->GetPoints();
        if (p->npoints == 0 || !pts)
            return set_status(p, FK_VTK_EINVAL, std::string(fn) + ": no points allocated");
        vtkDataArray *a = pts->GetData();
        const int t = type_of(a);
        if (t != FK_VTK_F64 && t != FK_VTK_F32)
            return set_status(p, FK_VTK_EINTERNAL, std::string(fn) + ": points of an unknown type");
        if (type)
            *type = static_cast<fk_vtk_type>(t);
        if (data)
            *data = a->GetVoidPointer(0);
        return ok(p);
    } catch (...) {
        report_exception(p, fn);
        return p->status;
    }
}

size_t fk_vtk_poly_array_count(const fk_vtk_poly *p)
{
    return p ? p->arrays.size() : 0;
}

int fk_vtk_poly_array_info(const fk_vtk_poly *p, size_t k, const char **name, int *ncomp,
                           fk_vtk_type *type, const void **data)
{
    const char *fn = "fk_vtk_poly_array_info";
    if (!p)
        return FK_VTK_EINVAL;
    try {
        if (k >= p->arrays.size())
            return set_status(p, FK_VTK_EINVAL,
                              std::string(fn) + ": array index " + std::to_string(k) +
                                  " is out of range (the poly has " +
                                  std::to_string(p->arrays.size()) + " arrays)");
        vtkDataArray *a = p->arrays[k].array;
        const int t = type_of(a);
        if (t < 0)
            return set_status(p, FK_VTK_EINTERNAL,
                              std::string(fn) + ": array " + quoted(a->GetName()) +
                                  " has an unknown type");
        // The name VTK keeps with the array (its own copy): unlike our
        // std::string's buffer it does not move when the vector grows.
        if (name)
            *name = a->GetName();
        if (ncomp)
            *ncomp = a->GetNumberOfComponents();
        if (type)
            *type = static_cast<fk_vtk_type>(t);
        if (data)
            *data = a->GetVoidPointer(0);
        return ok(p);
    } catch (...) {
        report_exception(p, fn);
        return p->status;
    }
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
    const char *fn = "fk_vtk_poly_set_normals";
    if (!p)
        return FK_VTK_EINVAL;
    try {
        int i = name ? find_array(p, name) : -1;
        if (i < 0)
            return set_status(p, FK_VTK_EINVAL,
                              std::string(fn) + ": no point array named " + quoted(name));
        vtkDataArray *a = p->arrays[static_cast<size_t>(i)].array;
        if (a->GetNumberOfComponents() != 3 ||
            (a->GetDataType() != VTK_DOUBLE && a->GetDataType() != VTK_FLOAT))
            return set_status(p, FK_VTK_EINVAL,
                              std::string(fn) + ": array " + quoted(name) +
                                  " must be f64 or f32 with 3 components");
        if (p->pd->GetPointData()->SetActiveNormals(name) < 0)
            return set_status(p, FK_VTK_EVTK,
                              std::string(fn) + ": VTK refused " + quoted(name) + " as normals");
        return ok(p);
    } catch (...) {
        report_exception(p, fn);
        return p->status;
    }
}

int fk_vtk_poly_set_scalars(fk_vtk_poly *p, const char *name)
{
    const char *fn = "fk_vtk_poly_set_scalars";
    if (!p)
        return FK_VTK_EINVAL;
    try {
        int i = name ? find_array(p, name) : -1;
        if (i < 0)
            return set_status(p, FK_VTK_EINVAL,
                              std::string(fn) + ": no point array named " + quoted(name));
        vtkDataArray *a = p->arrays[static_cast<size_t>(i)].array;
        if (a->GetNumberOfComponents() > 4)
            return set_status(p, FK_VTK_EINVAL,
                              std::string(fn) + ": array " + quoted(name) +
                                  " has more than 4 components");
        if (p->pd->GetPointData()->SetActiveScalars(name) < 0)
            return set_status(p, FK_VTK_EVTK,
                              std::string(fn) + ": VTK refused " + quoted(name) + " as scalars");
        return ok(p);
    } catch (...) {
        report_exception(p, fn);
        return p->status;
    }
}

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
        // (malloc + SetArray rather than SetNumberOfTuples: see make_array.)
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
