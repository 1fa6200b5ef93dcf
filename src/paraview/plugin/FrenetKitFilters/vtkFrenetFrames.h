/* vtkFrenetFrames -- the Frenet frame, curvature and torsion, with their
 * error bars, of every polyline of a vtkPolyData (ParaView's "Frenet
 * Frames" filter).
 *
 * Each polyline cell is one curve, sampled on its chord length
 * (track_fit.h's fk_track_chord_length), differentiated as frames.h's
 * fk_frames_from_samples does: each sample chooses its window and its
 * order (Order = 0, the default: auto; or 2, 4, 6, 8) unless Smoothing
 * gives the half window (0 auto, the default; -1 none; k samples each
 * side). A polyline with a repeated point (a zero chord) is skipped with a
 * warning, as is one with too few points for the order. The output is the
 * input with the point arrays T, N (the active normals), B, curvature,
 * torsion, curvature_error, torsion_error, tangent_error, frame_error,
 * speed, arclength, quaternion (scalar first, sign-continuous along each
 * polyline, frames.h), rotation_vector (in B3(pi)), darboux (tau T + kappa
 * B) and degenerate added; points on no polyline (or on one
 * too short for the order) get NaN and degenerate = 1. A point shared by
 * two polylines takes the last one's values. The input's own arrays pass
 * through. */
#ifndef vtkFrenetFrames_h
#define vtkFrenetFrames_h

#include "FrenetKitFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class FRENETKITFILTERS_EXPORT vtkFrenetFrames : public vtkPolyDataAlgorithm
{
public:
  static vtkFrenetFrames* New();
  vtkTypeMacro(vtkFrenetFrames, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetClampMacro(Order, int, 0, 8);
  vtkGetMacro(Order, int);
  vtkSetClampMacro(Smoothing, int, -1, 1000000);
  vtkGetMacro(Smoothing, int);

protected:
  vtkFrenetFrames() = default;
  ~vtkFrenetFrames() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  int Order = 0;
  int Smoothing = 0;
  vtkFrenetFrames(const vtkFrenetFrames&) = delete;
  void operator=(const vtkFrenetFrames&) = delete;
};

#endif
