/* vtkFrenetCurve -- a catalog curve (curve.h: helix, twisted_cubic,
 * viviani, line, coaster) sampled into its Frenet frames by the library's
 * verified step search (frames.h, fk_frames_compute, as `frenetkit
 * analyze` does), as one polyline with the arrays of vtkFrenetFrames
 * (ParaView's "Frenet Curve" source). Curve is the catalog name; Samples
 * >= 2; Range t0 < t1, or t0 == t1 (the default, 0 0) for the curve's own
 * range; Order 2, 4, 6 or 8 (default 8); the curve's parameters keep their
 * defaults. An unknown name, a bad range or a frame that cannot be
 * computed is an error in ParaView's output window and an empty output. */
#ifndef vtkFrenetCurve_h
#define vtkFrenetCurve_h

#include "FrenetKitFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class FRENETKITFILTERS_EXPORT vtkFrenetCurve : public vtkPolyDataAlgorithm
{
public:
  static vtkFrenetCurve* New();
  vtkTypeMacro(vtkFrenetCurve, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  vtkSetStdStringFromCharMacro(Curve);
  vtkGetCharFromStdStringMacro(Curve);
  vtkSetClampMacro(Samples, int, 2, 100000000);
  vtkGetMacro(Samples, int);
  vtkSetVector2Macro(Range, double);
  vtkGetVector2Macro(Range, double);
  vtkSetClampMacro(Order, int, 2, 8);
  vtkGetMacro(Order, int);

protected:
  vtkFrenetCurve();
  ~vtkFrenetCurve() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  std::string Curve = "helix";
  int Samples = 1000;
  double Range[2] = { 0, 0 };
  int Order = 8;
  vtkFrenetCurve(const vtkFrenetCurve&) = delete;
  void operator=(const vtkFrenetCurve&) = delete;
};

#endif
