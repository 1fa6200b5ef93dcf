/* The installed adapters against closed forms: the helix (cos t, sin t,
 * t/2) written as formulas has curvature 1 / (1 + 1/4) = 0.8; the geodesic
 * along the equator from longitude 0 to 10 degrees is the arc a pi / 18
 * (a = 6378137 m, the WGS84 equatorial radius). */
#include <frenetkit/expr/expr_curve.h>
#include <frenetkit/frames.h>
#include <frenetkit/geo/geo.h>
#include <math.h>
#include <stdio.h>

int main(void) {
  fk_expr_curve *e = fk_expr_curve_create();
  if (!e || fk_expr_curve_set(e, "cos(t)", "sin(t)", "t/2") != FK_OK) return 1;
  fk_frames f;
  if (fk_frames_compute(fk_expr_curve_eval, e, 0, 2 * FK_PI, 200, 8, &f, NULL) != FK_OK) return 2;
  /* order 8 on this helix: 1e-12 (README); 1e-9 leaves room */
  int bad = fabs(f.curvature[100] - 0.8) > 1e-9;
  fk_frames_free(&f);
  fk_expr_curve_free(e);
  fk_geo_path *p;
  if (fk_geo_path_create(FK_GEO_GEODESIC, 0, 0, 0, 10, 0, NULL, &p) != FK_OK) {
    fprintf(stderr, "%s\n", fk_geo_error());
    return 3;
  }
  /* GeographicLib: 15 nm; the closed form's rounding ~1e-9 m */
  bad |= fabs(fk_geo_path_length(p) - FK_WGS84_A * FK_PI / 18) > 1e-6;
  fk_geo_path_free(p);
  return bad ? 4 : 0;
}
