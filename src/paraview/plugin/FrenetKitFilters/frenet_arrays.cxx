// frenet_arrays.cxx -- see frenet_arrays.h.
#include "frenet_arrays.h"

#include <limits>

namespace
{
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

FrenetArrays::FrenetArrays(vtkPointData* pd, vtkIdType n)
{
  T = add_array(pd, "T", 3, n);
  N = add_array(pd, "N", 3, n);
  B = add_array(pd, "B", 3, n);
  Kappa = add_array(pd, "curvature", 1, n);
  Tau = add_array(pd, "torsion", 1, n);
  KappaE = add_array(pd, "curvature_error", 1, n);
  TauE = add_array(pd, "torsion_error", 1, n);
  TE = add_array(pd, "tangent_error", 1, n);
  FE = add_array(pd, "frame_error", 1, n);
  Speed = add_array(pd, "speed", 1, n);
  Arc = add_array(pd, "arclength", 1, n);
  Quat = add_array(pd, "quaternion", 4, n);
  RotVec = add_array(pd, "rotation_vector", 3, n);
  Darboux = add_array(pd, "darboux", 3, n);
  vtkNew<vtkUnsignedCharArray> d;
  d->SetName("degenerate");
  d->SetNumberOfTuples(n);
  d->Fill(1);
  pd->AddArray(d);
  Degenerate = d;
  pd->SetNormals(N);
}

void FrenetArrays::Set(const vtkIdType* ids, const fk_frames& f)
{
  for (size_t j = 0; j < f.n; j++)
  {
    const vtkIdType id = ids[j];
    const fk_vec3 v[5] = { f.T[j], f.N[j], f.B[j], f.rotation_vector[j], f.darboux[j] };
    vtkDoubleArray* a[5] = { T, N, B, RotVec, Darboux };
    for (int k = 0; k < 5; k++)
      a[k]->SetTuple3(id, v[k].x, v[k].y, v[k].z);
    Kappa->SetValue(id, f.curvature[j]);
    Tau->SetValue(id, f.torsion[j]);
    KappaE->SetValue(id, f.curvature_error[j]);
    TauE->SetValue(id, f.torsion_error[j]);
    TE->SetValue(id, f.tangent_error[j]);
    FE->SetValue(id, f.frame_error[j]);
    Speed->SetValue(id, f.speed[j]);
    Arc->SetValue(id, f.arclength[j]);
    const fk_quat q = f.quaternion[j]; // scalar first, sign-continuous along the line
    Quat->SetTuple4(id, q.a, q.b, q.c, q.d);
    Degenerate->SetValue(id, f.degenerate[j]);
  }
}
