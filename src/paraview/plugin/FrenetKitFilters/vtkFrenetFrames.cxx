// vtkFrenetFrames.cxx -- see vtkFrenetFrames.h.
#include "vtkFrenetFrames.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <limits>
#include <vector>

extern "C" {
#include "frenetkit/frames.h"
#include "frenetkit/sample_diff.h"
#include "frenetkit/track_fit.h"
}

vtkStandardNewMacro(vtkFrenetFrames);

void vtkFrenetFrames::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Order: " << this->Order << "\n" << indent << "Smoothing: " << this->Smoothing
     << "\n";
}

namespace
{
// A point array of n tuples of c components, NaN-filled, added to pd.
vtkDoubleArray* add_array(vtkPointData* pd, const char* name, int c, vtkIdType n)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(c);
  a->SetNumberOfTuples(n);
  a->Fill(std::numeric_limits<double>::quiet_NaN());
  pd->AddArray(a);
  return a;
}
} // namespace

int vtkFrenetFrames::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
    return 0;
  output->ShallowCopy(input);
  const vtkIdType n = input->GetNumberOfPoints();
  vtkPointData* pd = output->GetPointData();
  vtkDoubleArray* T = add_array(pd, "T", 3, n);
  vtkDoubleArray* N = add_array(pd, "N", 3, n);
  vtkDoubleArray* B = add_array(pd, "B", 3, n);
  vtkDoubleArray* kappa = add_array(pd, "curvature", 1, n);
  vtkDoubleArray* tau = add_array(pd, "torsion", 1, n);
  vtkDoubleArray* kappa_e = add_array(pd, "curvature_error", 1, n);
  vtkDoubleArray* tau_e = add_array(pd, "torsion_error", 1, n);
  vtkDoubleArray* T_e = add_array(pd, "tangent_error", 1, n);
  vtkDoubleArray* F_e = add_array(pd, "frame_error", 1, n);
  vtkDoubleArray* speed = add_array(pd, "speed", 1, n);
  vtkDoubleArray* arc = add_array(pd, "arclength", 1, n);
  vtkDoubleArray* quat = add_array(pd, "quaternion", 4, n);
  vtkDoubleArray* rotvec = add_array(pd, "rotation_vector", 3, n);
  vtkDoubleArray* darboux = add_array(pd, "darboux", 3, n);
  vtkNew<vtkUnsignedCharArray> degenerate;
  degenerate->SetName("degenerate");
  degenerate->SetNumberOfTuples(n);
  degenerate->Fill(1);
  pd->AddArray(degenerate);
  pd->SetNormals(N);

  const fk_sample_opts opts = {this->Order, this->Smoothing, {0, 0, 0}, 0, 0};
  const size_t need = fk_sample_min_points(&opts);
  vtkCellArray* lines = input->GetLines();
  vtkNew<vtkIdList> ids;
  vtkIdType cell = 0;
  std::vector<fk_vec3> p;
  std::vector<double> t;
  for (lines->InitTraversal(); lines->GetNextCell(ids); cell++)
  {
    const vtkIdType m = ids->GetNumberOfIds();
    if (m < 2 || static_cast<size_t>(m) < need)
    {
      vtkWarningMacro("polyline " << cell << ": " << m << " points are too few for the order ("
                                  << need << " needed); left out");
      continue;
    }
    p.resize(m);
    t.resize(m);
    for (vtkIdType j = 0; j < m; j++)
    {
      double x[3];
      input->GetPoint(ids->GetId(j), x);
      p[j] = fk_vec3{ x[0], x[1], x[2] };
    }
    const size_t bad = fk_track_chord_length(p.data(), m, t.data());
    if (bad)
    {
      vtkWarningMacro("polyline " << cell << ": point " << bad
                                  << " repeats the one before it (a zero chord); left out");
      continue;
    }
    fk_frames f;
    const fk_status st = fk_frames_from_samples(t.data(), p.data(), m, &opts, &f, nullptr);
    if (st != FK_OK && st != FK_EDEGENERATE)
    {
      vtkWarningMacro("polyline " << cell << ": " << fk_status_str(st) << "; left out");
      continue;
    }
    for (vtkIdType j = 0; j < m; j++)
    {
      const vtkIdType id = ids->GetId(j);
      const fk_vec3 v[5] = { f.T[j], f.N[j], f.B[j], f.rotation_vector[j], f.darboux[j] };
      vtkDoubleArray* a[5] = { T, N, B, rotvec, darboux };
      for (int k = 0; k < 5; k++)
        a[k]->SetTuple3(id, v[k].x, v[k].y, v[k].z);
      kappa->SetValue(id, f.curvature[j]);
      tau->SetValue(id, f.torsion[j]);
      kappa_e->SetValue(id, f.curvature_error[j]);
      tau_e->SetValue(id, f.torsion_error[j]);
      T_e->SetValue(id, f.tangent_error[j]);
      F_e->SetValue(id, f.frame_error[j]);
      speed->SetValue(id, f.speed[j]);
      arc->SetValue(id, f.arclength[j]);
      const fk_quat q = f.quaternion[j]; // scalar first, sign-continuous along the line
      quat->SetTuple4(id, q.a, q.b, q.c, q.d);
      degenerate->SetValue(id, f.degenerate[j]);
    }
    fk_frames_free(&f);
  }
  return 1;
}
