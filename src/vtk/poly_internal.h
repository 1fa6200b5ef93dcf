// poly_internal.h -- what the adapter's three C++ files share (not installed;
// C++ only): the poly itself and the way a call reports its outcome.
//
// poly.cxx builds a poly (frenetkit/vtk/poly.h), poly_write.cxx writes it
// (poly_write.h), poly_read.cxx hands its arrays back (poly_read.h). All three
// see the same struct, and every call records its status and message the same
// way, so the helpers below are defined once, in poly.cxx.
//
// Every extern "C" function body is wrapped in a try/catch that turns any
// C++ exception into a status (report_exception: std::bad_alloc ->
// FK_VTK_ENOMEM, anything else -> FK_VTK_EINTERNAL); nothing is allowed to
// unwind into C.
#ifndef FK_VTK_POLY_INTERNAL_H
#define FK_VTK_POLY_INTERNAL_H

#include "frenetkit/vtk/poly.h"

#include "vtk_messages.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

// The C side sees int64_t / int32_t; VTK stores vtkTypeInt64 / vtkTypeInt32.
// They are the same width and signedness (two's complement fixed-width
// types), which is what makes handing out VTK's own buffers legitimate.
static_assert(sizeof(vtkTypeInt64) == sizeof(int64_t), "vtkTypeInt64 is not 64-bit");
static_assert(sizeof(vtkTypeInt32) == sizeof(int32_t), "vtkTypeInt32 is not 32-bit");
static_assert(std::numeric_limits<vtkTypeInt64>::is_signed, "vtkTypeInt64 unsigned");
static_assert(sizeof(vtkIdType) == 8, "frenetkit needs VTK built with 64-bit ids");

namespace fk_vtk_internal {

// One appended point-data array: the VTK array plus its name.
struct Slot {
    std::string name;
    vtkSmartPointer<vtkDataArray> array;
};

// Indexed by fk_vtk_cell_kind, for messages.
inline constexpr const char *kind_names[4] = {"verts", "lines", "strips", "polys"};

// Record the outcome of a call on p; returns s for chaining.
fk_vtk_status set_status(const fk_vtk_poly *p, fk_vtk_status s, const std::string &msg);

// Success: FK_VTK_OK and an empty message.
fk_vtk_status ok(const fk_vtk_poly *p);

// From a catch block: the exception being handled, as a status and a message
// naming fn. Never throws; a NULL p is ignored.
void report_exception(const fk_vtk_poly *p, const char *fn) noexcept;

} // namespace fk_vtk_internal

struct fk_vtk_poly {
    vtkSmartPointer<vtkPolyData> pd;
    std::vector<fk_vtk_internal::Slot> arrays; // creation order (also VTK's order)
    size_t npoints = 0;                        // 0: no points yet
    vtkSmartPointer<vtkCellArray> cells[4];    // by fk_vtk_cell_kind; null: none
    // "mutable": fk_vtk_poly_write and the read-back take a const poly but
    // report through it.
    mutable fk_vtk_status status = FK_VTK_OK;
    mutable std::string message;
};

#endif
