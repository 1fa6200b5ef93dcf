/* The helix's frames straight into a .vtp: the curvature of the circular
 * helix a = b = 1, c = 1/2 is a / (a^2 + c^2) = 0.8 exactly. */
#include <frenetkit/curve.h>
#include <frenetkit/vtk/frames_vtp.h>
#include <math.h>
#include <stdio.h>

int main(int argc, char **argv) {
  const fk_curve *c = fk_catalog_find("helix");
  double p[3] = {1, 1, 0.5};
  fk_frames f;
  fk_vtk_poly *poly;
  char err[512];
  if (argc < 2 || fk_frames_curve_poly(200, &poly, &f, err, sizeof err) != FK_VTK_OK) return 1;
  if (fk_frames_compute_into(c->alpha, p, 0, 2 * FK_PI, 8, &f, NULL) != FK_OK) return 2;
  if (fabs(f.curvature[100] - 0.8) > 1e-9) return 3;
  if (fk_vtk_poly_write(poly, argv[1], FK_VTK_LZ4, 0) != FK_VTK_OK) {
    fprintf(stderr, "%s\n", fk_vtk_poly_error(poly));
    return 4;
  }
  fk_vtk_poly_free(poly);
  return 0;
}
