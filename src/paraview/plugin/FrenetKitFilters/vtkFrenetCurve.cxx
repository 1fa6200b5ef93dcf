// vtkFrenetCurve.cxx -- see vtkFrenetCurve.h.
#include "vtkFrenetCurve.h"

#include "frenet_arrays.h"

#include "vtkCellArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <vector>

extern "C" {
#include "frenetkit/curve.h"
#include "frenetkit/frames.h"
}

vtkStandardNewMacro(vtkFrenetCurve);

vtkFrenetCurve::vtkFrenetCurve()
{
  this->SetNumberOfInputPorts(0);
}

void vtkFrenetCurve::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Curve: " << this->Curve << "\n"
     << indent << "Samples: " << this->Samples << "\n"
     << indent << "Range: " << this->Range[0] << " " << this->Range[1] << "\n"
     << indent << "Order: " << this->Order << "\n";
}

int vtkFrenetCurve::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* out)
{
  vtkPolyData* output = vtkPolyData::GetData(out, 0);
  const fk_curve* c = fk_catalog_find(this->Curve.c_str());
  if (!c)
  {
    vtkErrorMacro("Curve '" << this->Curve << "' is not in the catalog (helix, twisted_cubic, "
                            "viviani, line, coaster)");
    return 0;
  }
  double p[FK_CURVE_MAX_PARAMS];
  fk_curve_default_params(c, p);
  const bool own = this->Range[0] == this->Range[1];
  const double t0 = own ? c->t0 : this->Range[0], t1 = own ? c->t1 : this->Range[1];
  if (!(t0 < t1))
  {
    vtkErrorMacro("Range " << t0 << " " << t1 << " is not t0 < t1");
    return 0;
  }
  fk_frames f;
  double bad_t = 0;
  const fk_status st =
    fk_frames_compute(c->alpha, p, t0, t1, static_cast<size_t>(this->Samples), this->Order, &f, &bad_t);
  if (st != FK_OK && st != FK_EDEGENERATE)
  {
    vtkErrorMacro("Curve '" << this->Curve << "': " << fk_status_str(st));
    return 0;
  }
  const vtkIdType n = static_cast<vtkIdType>(f.n);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  std::vector<vtkIdType> ids(f.n);
  for (vtkIdType i = 0; i < n; i++)
  {
    pts->SetPoint(i, f.point[i].x, f.point[i].y, f.point[i].z);
    ids[i] = i;
  }
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(n, ids.data());
  output->SetPoints(pts);
  output->SetLines(lines);
  FrenetArrays arrays(output->GetPointData(), n);
  arrays.Set(ids.data(), f);
  fk_frames_free(&f);
  return 1;
}
