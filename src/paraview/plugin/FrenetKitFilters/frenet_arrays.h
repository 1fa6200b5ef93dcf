// frenet_arrays.h -- the point arrays of a polyline's frames (frames.h), as
// both FrenetFrames and FrenetCurve write them: T, N (the active normals),
// B, curvature, torsion, curvature_error, torsion_error, tangent_error,
// frame_error, speed, arclength, quaternion, rotation_vector, darboux and
// degenerate. Private to the plugin.
#ifndef frenet_arrays_h
#define frenet_arrays_h

#include "vtkDoubleArray.h"
#include "vtkPointData.h"
#include "vtkUnsignedCharArray.h"

extern "C" {
#include "frenetkit/frames.h"
}

class FrenetArrays
{
public:
  // Adds the arrays to pd for n points: NaN, degenerate = 1 (no frame).
  FrenetArrays(vtkPointData* pd, vtkIdType n);
  // Point ids[j] gets sample j of f, j < f.n.
  void Set(const vtkIdType* ids, const fk_frames& f);

private:
  vtkDoubleArray *T, *N, *B, *Kappa, *Tau, *KappaE, *TauE, *TE, *FE, *Speed, *Arc, *Quat, *RotVec,
    *Darboux;
  vtkUnsignedCharArray* Degenerate;
};

#endif
