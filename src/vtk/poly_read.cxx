// poly_read.cxx -- the read-back behind frenetkit/vtk/poly_read.h: a poly's
// points and point arrays as they were allocated, for writers of other
// formats (the CSV table, src/io/csv_table.c).

#include "frenetkit/vtk/poly_read.h"

#include "poly_internal.h"

#include <vtkPoints.h>

#include <string>

using namespace fk_vtk_internal;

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

} // extern "C"
