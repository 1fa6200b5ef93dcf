// vtkFrenetFrames.cxx -- see vtkFrenetFrames.h.
#include "vtkFrenetFrames.h"

#include "frenet_arrays.h"

#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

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

int vtkFrenetFrames::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
    return 0;
  output->ShallowCopy(input);
  const vtkIdType n = input->GetNumberOfPoints();
  FrenetArrays arrays(output->GetPointData(), n);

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
    arrays.Set(ids->GetPointer(0), f);
    fk_frames_free(&f);
  }
  return 1;
}
