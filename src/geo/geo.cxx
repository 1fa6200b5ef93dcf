// geo.cxx -- the GeographicLib adapter behind frenetkit/geo/geo.h: WGS84
// Geocentric, LocalCartesian, Geodesic(Line) and Rhumb(Line) under a C
// interface. Every entry point catches everything: no exception leaves.
#include "frenetkit/geo/geo.h"

#include <GeographicLib/Constants.hpp>
#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/GeodesicLine.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <GeographicLib/Rhumb.hpp>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <exception>
#include <limits>
#include <new>
#include <vector>

using GeographicLib::Geocentric;
using GeographicLib::Geodesic;
using GeographicLib::GeodesicLine;
using GeographicLib::LocalCartesian;
using GeographicLib::Rhumb;
using GeographicLib::RhumbLine;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
// |h| below 1e7 m: far above any aircraft, and within twice the 5000 km over
// which GeographicLib documents its reverse conversion to 7 nm (it stays
// accurate to round-off beyond, Geocentric.hpp: "accurate results for all
// finite inputs").
const double kMaxHeight = 1e7;

thread_local char g_err[256];

fk_status fail(fk_status s, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(g_err, sizeof g_err, fmt, ap);
  va_end(ap);
  return s;
}

// Run f, turning any exception into a status and a message.
template <class F> fk_status guarded(const char *what, F f) {
  try {
    return f();
  } catch (const std::bad_alloc &) {
    return fail(FK_ENOMEM, "%s: out of memory", what);
  } catch (const std::exception &e) {
    return fail(FK_EINVAL, "%s: %s", what, e.what());
  } catch (...) {
    return fail(FK_EINVAL, "%s: unknown C++ exception", what);
  }
}

fk_status check_latlon(const char *what, double lat, double lon) {
  if (!std::isfinite(lat) || lat < -90 || lat > 90)
    return fail(FK_EINVAL, "%s: latitude %.17g is outside [-90, 90]", what, lat);
  if (!std::isfinite(lon))
    return fail(FK_EINVAL, "%s: longitude %.17g is not finite", what, lon);
  return FK_OK;
}

fk_status check_height(const char *what, double h) {
  if (!std::isfinite(h) || std::fabs(h) >= kMaxHeight)
    return fail(FK_EINVAL, "%s: height %.17g is not finite or not below 1e7 m in size", what, h);
  return FK_OK;
}

const Geocentric &earth() { return Geocentric::WGS84(); }

// A row-major 3x3 from GeographicLib (v_frame = M v_local) as fk_mat3.
fk_mat3 to_mat3(const std::vector<double> &M) {
  fk_mat3 R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R.m[i][j] = M[static_cast<size_t>(3 * i + j)];
  return R;
}

fk_vec3 nan3() { return fk_vec3{kNaN, kNaN, kNaN}; }

// Same-point test for the inverse problem: equal latitudes and longitudes
// equal modulo 360 (or both at the same pole, where longitude is moot).
bool coincident(double lat1, double lon1, double lat2, double lon2) {
  if (lat1 != lat2) return false;
  if (std::fabs(lat1) == 90) return true;
  return std::remainder(lon2 - lon1, 360.0) == 0;
}

bool antipodal(double lat1, double lon1, double lat2, double lon2) {
  if (lat2 != -lat1) return false;
  if (std::fabs(lat1) == 90) return true; // opposite poles
  return std::fabs(std::remainder(lon2 - lon1, 360.0)) == 180;
}

} // namespace

struct fk_geo_enu {
  LocalCartesian lc;
  fk_vec3 x0;  // origin in ECEF
  fk_mat3 R;   // origin's east, north, up (columns) in ECEF
  explicit fk_geo_enu(double lat0, double lon0, double h0)
      : lc(lat0, lon0, h0, Geocentric::WGS84()) {}
};

struct fk_geo_path {
  fk_geo_kind kind;
  double h, length, azi1, azi2;
  Rhumb rhumb;              // owned: RhumbLine keeps a reference to it
  GeodesicLine gline;       // used for FK_GEO_GEODESIC
  RhumbLine *rline;         // used for FK_GEO_RHUMB (refers to rhumb)
  bool enu;                 // positions in frame's ENU (else ECEF)
  fk_geo_enu frame;
  fk_geo_path(fk_geo_kind k, double height, const fk_geo_enu *f)
      : kind(k), h(height), length(0), azi1(0), azi2(0),
        rhumb(GeographicLib::Constants::WGS84_a(),
              GeographicLib::Constants::WGS84_f(), true),
        gline(), rline(nullptr), enu(f != nullptr),
        frame(f ? *f : fk_geo_enu(0, 0, 0)) {}
  ~fk_geo_path() { delete rline; }
  fk_geo_path(const fk_geo_path &) = delete;
  fk_geo_path &operator=(const fk_geo_path &) = delete;

  // lat, lon, azimuth at s on the ellipsoid.
  void at(double s, double &lat, double &lon, double &azi) const {
    if (kind == FK_GEO_GEODESIC) {
      gline.Position(s, lat, lon, azi);
    } else {
      rline->Position(s, lat, lon);
      azi = azi1;
    }
  }
};

extern "C" {

const char *fk_geo_error(void) { return g_err; }

fk_status fk_geo_ecef_forward(double lat, double lon, double h, fk_vec3 *xyz) {
  return guarded("ecef forward", [&]() {
    fk_status s = check_latlon("ecef forward", lat, lon);
    if (s == FK_OK) s = check_height("ecef forward", h);
    if (s != FK_OK) return s;
    fk_vec3 p;
    earth().Forward(lat, lon, h, p.x, p.y, p.z);
    if (xyz) *xyz = p;
    return FK_OK;
  });
}

fk_status fk_geo_ecef_reverse(fk_vec3 xyz, double *lat, double *lon, double *h) {
  return guarded("ecef reverse", [&]() {
    if (!std::isfinite(xyz.x) || !std::isfinite(xyz.y) || !std::isfinite(xyz.z))
      return fail(FK_EINVAL, "ecef reverse: the point is not finite");
    double la, lo, he;
    earth().Reverse(xyz.x, xyz.y, xyz.z, la, lo, he);
    if (lat) *lat = la;
    if (lon) *lon = lo;
    if (h) *h = he;
    return FK_OK;
  });
}

fk_status fk_geo_ecef_axes(double lat, double lon, fk_mat3 *axes) {
  return guarded("ecef axes", [&]() {
    fk_status s = check_latlon("ecef axes", lat, lon);
    if (s != FK_OK) return s;
    std::vector<double> M(9);
    double x, y, z;
    earth().Forward(lat, lon, 0, x, y, z, M);
    if (axes) *axes = to_mat3(M);
    return FK_OK;
  });
}

fk_status fk_geo_up(double lat, double lon, fk_vec3 *up) {
  fk_mat3 R;
  fk_status s = fk_geo_ecef_axes(lat, lon, &R);
  if (s == FK_OK && up) *up = fk_vec3{R.m[0][2], R.m[1][2], R.m[2][2]};
  return s;
}

fk_status fk_geo_enu_create(double lat0, double lon0, double h0, fk_geo_enu **out) {
  if (out) *out = nullptr;
  return guarded("enu frame", [&]() {
    if (!out) return fail(FK_EINVAL, "enu frame: no place for the result");
    fk_status s = check_latlon("enu frame origin", lat0, lon0);
    if (s == FK_OK) s = check_height("enu frame origin", h0);
    if (s != FK_OK) return s;
    fk_geo_enu *e = new fk_geo_enu(lat0, lon0, h0);
    std::vector<double> M(9);
    earth().Forward(lat0, lon0, h0, e->x0.x, e->x0.y, e->x0.z, M);
    e->R = to_mat3(M);
    *out = e;
    return FK_OK;
  });
}

void fk_geo_enu_free(fk_geo_enu *e) { delete e; }

fk_status fk_geo_enu_forward(const fk_geo_enu *e, double lat, double lon,
                             double h, fk_vec3 *enu, fk_mat3 *axes) {
  return guarded("enu forward", [&]() {
    if (!e) return fail(FK_EINVAL, "enu forward: no frame");
    fk_status s = check_latlon("enu forward", lat, lon);
    if (s == FK_OK) s = check_height("enu forward", h);
    if (s != FK_OK) return s;
    std::vector<double> M(9);
    fk_vec3 p;
    e->lc.Forward(lat, lon, h, p.x, p.y, p.z, M);
    if (enu) *enu = p;
    if (axes) *axes = to_mat3(M);
    return FK_OK;
  });
}

fk_status fk_geo_enu_reverse(const fk_geo_enu *e, fk_vec3 enu, double *lat,
                             double *lon, double *h, fk_mat3 *axes) {
  return guarded("enu reverse", [&]() {
    if (!e) return fail(FK_EINVAL, "enu reverse: no frame");
    if (!std::isfinite(enu.x) || !std::isfinite(enu.y) || !std::isfinite(enu.z))
      return fail(FK_EINVAL, "enu reverse: the point is not finite");
    std::vector<double> M(9);
    double la, lo, he;
    e->lc.Reverse(enu.x, enu.y, enu.z, la, lo, he, M);
    if (lat) *lat = la;
    if (lon) *lon = lo;
    if (h) *h = he;
    if (axes) *axes = to_mat3(M);
    return FK_OK;
  });
}

fk_vec3 fk_geo_enu_from_ecef(const fk_geo_enu *e, fk_vec3 x) {
  if (!e) return nan3();
  const fk_mat3 &R = e->R;
  double d[3] = {x.x - e->x0.x, x.y - e->x0.y, x.z - e->x0.z};
  double v[3];
  for (int j = 0; j < 3; ++j) v[j] = R.m[0][j] * d[0] + R.m[1][j] * d[1] + R.m[2][j] * d[2];
  return fk_vec3{v[0], v[1], v[2]};
}

fk_vec3 fk_geo_enu_to_ecef(const fk_geo_enu *e, fk_vec3 v) {
  if (!e) return nan3();
  const fk_mat3 &R = e->R;
  double w[3] = {v.x, v.y, v.z}, x[3];
  for (int i = 0; i < 3; ++i) x[i] = R.m[i][0] * w[0] + R.m[i][1] * w[1] + R.m[i][2] * w[2];
  return fk_vec3{e->x0.x + x[0], e->x0.y + x[1], e->x0.z + x[2]};
}

fk_status fk_geo_inverse(fk_geo_kind kind, double lat1, double lon1, double lat2,
                         double lon2, double *s12, double *azi1, double *azi2) {
  return guarded("inverse problem", [&]() {
    fk_status s = check_latlon("start", lat1, lon1);
    if (s == FK_OK) s = check_latlon("end", lat2, lon2);
    if (s != FK_OK) return s;
    double d, a1, a2;
    if (kind == FK_GEO_GEODESIC) {
      Geodesic::WGS84().Inverse(lat1, lon1, lat2, lon2, d, a1, a2);
    } else if (kind == FK_GEO_RHUMB) {
      Rhumb rh(GeographicLib::Constants::WGS84_a(), GeographicLib::Constants::WGS84_f(), true);
      rh.Inverse(lat1, lon1, lat2, lon2, d, a1);
      a2 = a1;
    } else {
      return fail(FK_EINVAL, "inverse problem: unknown path kind %d", static_cast<int>(kind));
    }
    if (s12) *s12 = d;
    if (azi1) *azi1 = a1;
    if (azi2) *azi2 = a2;
    return FK_OK;
  });
}

namespace {

const char *kind_name(fk_geo_kind k) { return k == FK_GEO_RHUMB ? "rhumb line" : "geodesic"; }

// The common tail of both constructors: the line from (lat1, lon1) at azi1
// of the given length.
fk_status make_path(fk_geo_kind kind, double lat1, double lon1, double azi1,
                    double length, double h, const fk_geo_enu *frame,
                    fk_geo_path **out) {
  fk_geo_path *p = new fk_geo_path(kind, h, frame);
  p->length = length;
  p->azi1 = azi1;
  if (kind == FK_GEO_GEODESIC) {
    p->gline = Geodesic::WGS84().Line(lat1, lon1, azi1);
  } else {
    p->rline = new RhumbLine(p->rhumb.Line(lat1, lon1, azi1));
  }
  double lat2, lon2, azi2;
  p->at(length, lat2, lon2, azi2);
  if (!std::isfinite(lat2) || !std::isfinite(lon2)) {
    delete p;
    return fail(FK_EINVAL, "%s: the path passes through a pole before its end", kind_name(kind));
  }
  p->azi2 = azi2;
  *out = p;
  return FK_OK;
}

// What both path constructors check first: a place for the result, the
// kind, and the start.
fk_status check_path_start(fk_geo_kind kind, double lat1, double lon1, fk_geo_path **out) {
  if (!out) return fail(FK_EINVAL, "%s: no place for the result", kind_name(kind));
  if (kind != FK_GEO_GEODESIC && kind != FK_GEO_RHUMB)
    return fail(FK_EINVAL, "path: unknown kind %d", static_cast<int>(kind));
  return check_latlon("start", lat1, lon1);
}

} // namespace

fk_status fk_geo_path_create(fk_geo_kind kind, double lat1, double lon1,
                             double lat2, double lon2, double h,
                             const fk_geo_enu *frame, fk_geo_path **out) {
  if (out) *out = nullptr;
  return guarded(kind_name(kind), [&]() {
    fk_status s = check_path_start(kind, lat1, lon1, out);
    if (s == FK_OK) s = check_latlon("end", lat2, lon2);
    if (s == FK_OK) s = check_height(kind_name(kind), h);
    if (s != FK_OK) return s;
    if (coincident(lat1, lon1, lat2, lon2))
      return fail(FK_EINVAL, "%s: the start and the end are the same point", kind_name(kind));
    if (kind == FK_GEO_GEODESIC && antipodal(lat1, lon1, lat2, lon2))
      return fail(FK_EINVAL,
                  "geodesic: the points are antipodal, so the geodesic between them is not unique");
    double s12, azi1, azi2;
    s = fk_geo_inverse(kind, lat1, lon1, lat2, lon2, &s12, &azi1, &azi2);
    if (s != FK_OK) return s;
    if (kind == FK_GEO_RHUMB && (std::fabs(lat1) == 90 || std::fabs(lat2) == 90) &&
        std::fabs(azi1) != 0 && std::fabs(azi1) != 180)
      return fail(FK_EINVAL,
                  "rhumb line: an end at a pole off the meridian: the rhumb line would "
                  "spiral round the pole infinitely often");
    if (!(s12 > 0))
      return fail(FK_EINVAL, "%s: the start and the end are the same point", kind_name(kind));
    return make_path(kind, lat1, lon1, azi1, s12, h, frame, out);
  });
}

fk_status fk_geo_path_create_direct(fk_geo_kind kind, double lat1, double lon1,
                                    double azi1, double length, double h,
                                    const fk_geo_enu *frame, fk_geo_path **out) {
  if (out) *out = nullptr;
  return guarded(kind_name(kind), [&]() {
    fk_status s = check_path_start(kind, lat1, lon1, out);
    if (s == FK_OK) s = check_height(kind_name(kind), h);
    if (s != FK_OK) return s;
    if (!std::isfinite(azi1))
      return fail(FK_EINVAL, "%s: azimuth %.17g is not finite", kind_name(kind), azi1);
    if (!std::isfinite(length) || !(length > 0))
      return fail(FK_EINVAL, "%s: length %.17g must be positive and finite", kind_name(kind), length);
    return make_path(kind, lat1, lon1, azi1, length, h, frame, out);
  });
}

void fk_geo_path_free(fk_geo_path *p) { delete p; }

fk_vec3 fk_geo_path_alpha(double s, const void *path) {
  const fk_geo_path *p = static_cast<const fk_geo_path *>(path);
  if (!p || !std::isfinite(s)) return nan3();
  try {
    double lat, lon, azi;
    p->at(s, lat, lon, azi);
    if (!std::isfinite(lat) || !std::isfinite(lon)) return nan3();
    fk_vec3 x;
    if (p->enu)
      p->frame.lc.Forward(lat, lon, p->h, x.x, x.y, x.z);
    else
      earth().Forward(lat, lon, p->h, x.x, x.y, x.z);
    return x;
  } catch (...) {
    return nan3();
  }
}

double fk_geo_path_length(const fk_geo_path *p) { return p ? p->length : 0; }

void fk_geo_path_azimuths(const fk_geo_path *p, double *azi1, double *azi2) {
  if (azi1) *azi1 = p ? p->azi1 : kNaN;
  if (azi2) *azi2 = p ? p->azi2 : kNaN;
}

fk_status fk_geo_path_position(const fk_geo_path *p, double s, double *lat,
                               double *lon, double *azi) {
  return guarded("path position", [&]() {
    if (!p) return fail(FK_EINVAL, "path position: no path");
    if (!std::isfinite(s)) return fail(FK_EINVAL, "path position: s %.17g is not finite", s);
    double la, lo, az;
    p->at(s, la, lo, az);
    if (!std::isfinite(la) || !std::isfinite(lo))
      return fail(FK_EINVAL, "path position: s = %.17g is past a pole", s);
    if (lat) *lat = la;
    if (lon) *lon = lo;
    if (azi) *azi = az;
    return FK_OK;
  });
}

fk_status fk_geo_path_local_axes(const fk_geo_path *p, fk_vec3 point, fk_mat3 *axes) {
  if (!p) return fail(FK_EINVAL, "local axes: no path");
  if (p->enu) return fk_geo_enu_reverse(&p->frame, point, nullptr, nullptr, nullptr, axes);
  double lat, lon;
  fk_status s = fk_geo_ecef_reverse(point, &lat, &lon, nullptr);
  return s == FK_OK ? fk_geo_ecef_axes(lat, lon, axes) : s;
}

} // extern "C"
