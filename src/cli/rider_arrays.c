#include "rider_arrays.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "args.h"
#include "rider_report.h"

const char rider_options_help[] =
    "rider physics (metres, z up; g-forces in the rider's frame):\n"
    "  --speed V0        speed from energy, V0 m/s at the first sample (or on the lift)\n"
    "  --friction MU     rolling friction coefficient (default 0)\n"
    "  --drag K          drag, a deceleration K v^2 (1/m; default 0)\n"
    "  --lift            a chain pulls the train at V0 up to the highest point\n"
    "  --heartline H     the forces at the rider's heart, H m above the track\n"
    "  --gravity G       m/s^2 (default 9.80665)\n"
    "  --vehicle V       whose up the rider feels: coaster (the file's up vectors,\n"
    "                    NoLimits 2, else banked for zero lateral force), ground\n"
    "                    (cars, bikes, trains, runners: the horizontal road's up, so\n"
    "                    a flat turn is lateral g; adds the \"ground\" report: speed,\n"
    "                    grade, tightest turn, stops), aircraft (coordinated flight:\n"
    "                    banked for zero lateral force, up vectors ignored), or auto\n"
    "                    (default: ground on a geodetic track, coaster otherwise)\n";

static const char *const vehicle_names[] = {"auto", "coaster", "ground", "aircraft"};

const char *vehicle_name(vehicle_kind v) {
  return (unsigned)v < sizeof vehicle_names / sizeof *vehicle_names ? vehicle_names[v] : "?";
}

void rider_cli_init(rider_cli *r) {
  memset(r, 0, sizeof *r);
  r->opts = fk_rider_opts_default();
}

/* A finite value >= 0 for opt. */
static int non_negative(const char *opt, int argc, char **argv, int *i, double *out) {
  const char *v = option_value(argc, argv, i);
  if (!v || parse_double(opt, v, out)) return -1;
  if (*out < 0) {
    message_error("%s '%s' must not be negative", opt, v);
    return -1;
  }
  return 1;
}

int rider_option(rider_cli *r, int argc, char **argv, int *i) {
  const char *a = argv[*i], *v;
  if (!strcmp(a, "--speed")) {
    r->energy = 1;
    return non_negative(a, argc, argv, i, &r->opts.v0);
  }
  if (!strcmp(a, "--friction")) return non_negative(a, argc, argv, i, &r->opts.friction);
  if (!strcmp(a, "--drag")) return non_negative(a, argc, argv, i, &r->opts.drag);
  if (!strcmp(a, "--lift")) {
    r->lift = 1;
    return 1;
  }
  if (!strcmp(a, "--heartline")) {
    return (v = option_value(argc, argv, i)) && !parse_double(a, v, &r->opts.heartline)
               ? 1 : -1;
  }
  if (!strcmp(a, "--vehicle")) {
    if (!(v = option_value(argc, argv, i))) return -1;
    for (size_t k = 0; k < sizeof vehicle_names / sizeof *vehicle_names; k++)
      if (!strcmp(v, vehicle_names[k])) {
        r->vehicle = (vehicle_kind)k;
        return 1;
      }
    message_error("--vehicle '%s' is not one of coaster, ground, aircraft, auto", v);
    return -1;
  }
  if (!strcmp(a, "--gravity")) {
    if (non_negative(a, argc, argv, i, &r->opts.gravity) < 0) return -1;
    if (r->opts.gravity == 0) {
      message_error("--gravity must be positive");
      return -1;
    }
    return 1;
  }
  return 0;
}

int rider_wanted(const rider_cli *r, int timed_input) {
  return r->energy || timed_input;
}

int rider_options_check(const rider_cli *r, int timed_input) {
  if (r->energy) {
    if (r->lift && r->opts.v0 == 0) {
      message_error("--lift needs a positive --speed (the chain's speed)");
      return -1;
    }
    return 0;
  }
  const char *missing = r->opts.friction != 0 ? "--friction"
                        : r->opts.drag != 0   ? "--drag"
                        : r->lift             ? "--lift"
                                              : NULL;
  if (missing) {
    message_error("%s needs --speed V0 (speed from energy)", missing);
    return -1;
  }
  if (!timed_input && (r->opts.heartline != 0 || r->opts.gravity != FK_STANDARD_GRAVITY ||
                       r->vehicle != VEHICLE_AUTO)) {
    message_error("%s needs --speed V0 or a track with time stamps",
                 r->opts.heartline != 0                   ? "--heartline"
                 : r->opts.gravity != FK_STANDARD_GRAVITY ? "--gravity"
                                                          : "--vehicle");
    return -1;
  }
  return 0;
}

/* The sample after the highest point: a chain lift ends there. */
static size_t highest_point_end(const fk_frames *f) {
  size_t top = 0;
  for (size_t i = 1; i < f->n; i++)
    if (f->point[i].z > f->point[top].z) top = i;
  return top + 1;
}

/* The message for a failed fk_rider_compute. */
static void rider_error(fk_status st, const rider_cli *r, const fk_frames *f) {
  const size_t i = r->sum.bad_sample;
  const double t = i < f->n ? f->t[i] : 0.0;
  if (st == FK_EDEGENERATE) /* rider.h: at least one sample needs a tangent */
    message_error("rider physics: no sample has a tangent (the speed is zero within its error "
                 "bar everywhere), so the rider has no direction");
  else if (st == FK_EINVAL && i < f->n && r->vehicle_used == VEHICLE_GROUND)
    /* rider.h: an up vector parallel to T; the road's up is z */
    message_error("--vehicle ground: the track is vertical at sample %zu (t = %.17g), where a "
                 "road has no up (the horizontal is not defined); use --vehicle aircraft or "
                 "coaster for a track that climbs vertically", i, t);
  else if (st == FK_EINVAL && i < f->n && r->opts.up)
    message_error("rider physics: the file's up vector is parallel to the track at sample %zu "
                 "(t = %.17g); use --vehicle aircraft to bank for zero lateral force instead",
                 i, t);
  else
    message_error("rider physics: %s at sample %zu (t = %.17g)", fk_status_str(st), i, t);
}

/* The vehicle that auto stands for (rider_arrays.h). */
static vehicle_kind resolve_vehicle(const rider_cli *r) {
  if (r->vehicle != VEHICLE_AUTO) return r->vehicle;
  return r->enu ? VEHICLE_GROUND : VEHICLE_COASTER;
}

int add_rider_arrays(analysis *a, rider_cli *r, int timed, const fk_vec3 *up) {
  fk_vtk_poly *p = a->poly;
  fk_rider out = {0};
  fk_vec3 *road_up = NULL;
  r->vehicle_used = resolve_vehicle(r);
  r->opts.timed = timed && !r->energy;
  if (r->vehicle_used == VEHICLE_GROUND) {
    /* rider.h makes each up[i] perpendicular to T_i: (0, 0, 1) becomes the
     * horizontal road's up in the vertical plane through T */
    if (!(road_up = malloc(a->frames.n * sizeof *road_up))) {
      message_error("out of memory for the road's up vectors");
      return -1;
    }
    for (size_t i = 0; i < a->frames.n; i++) road_up[i] = (fk_vec3){0, 0, 1};
  }
  r->opts.up = r->vehicle_used == VEHICLE_GROUND ? road_up
               : r->vehicle_used == VEHICLE_COASTER ? up
                                                        : NULL; /* aircraft: banked */
  r->opts.lift_end = r->lift ? highest_point_end(&a->frames) : 0;
  r->frames = &a->frames;
  if (!(out.speed = fk_vtk_poly_array_f64(p, "rider_speed", 1)) ||
      !(out.time = fk_vtk_poly_array_f64(p, "rider_time", 1)) ||
      !(out.g_vertical = fk_vtk_poly_array_f64(p, "g_vertical", 1)) ||
      !(out.g_lateral = fk_vtk_poly_array_f64(p, "g_lateral", 1)) ||
      !(out.g_longitudinal = fk_vtk_poly_array_f64(p, "g_longitudinal", 1)) ||
      !(out.g_vertical_error = fk_vtk_poly_array_f64(p, "g_vertical_error", 1)) ||
      !(out.g_lateral_error = fk_vtk_poly_array_f64(p, "g_lateral_error", 1)) ||
      !(out.g_longitudinal_error = fk_vtk_poly_array_f64(p, "g_longitudinal_error", 1)) ||
      !(out.up = (fk_vec3 *)fk_vtk_poly_array_f64(p, "rider_up", 3)) ||
      !(out.left = (fk_vec3 *)fk_vtk_poly_array_f64(p, "rider_left", 3)) ||
      !(out.weightless = fk_vtk_poly_array_u8(p, "weightless", 1)) ||
      !(out.weightless_possible = fk_vtk_poly_array_u8(p, "weightless_possible", 1))) {
    message_error("cannot allocate the rider arrays: %s", fk_vtk_poly_error(p));
    free(road_up);
    return -1;
  }
  fk_status st = fk_rider_compute(&a->frames, a->rmf_normal, &r->opts, &out, &r->sum);
  if (st != FK_OK) rider_error(st, r, &a->frames);
  r->front_disagreements = fk_rider_front_disagreements(&a->frames, r->opts.front,
                                                        r->opts.front_error, &r->front_first);
  /* the rider keeps no pointer to the up vectors: the road's go now */
  free(road_up);
  r->opts.up = r->vehicle_used == VEHICLE_COASTER ? up : NULL;
  if (st != FK_OK) return -1;
  r->speed = out.speed;
  r->g[0] = out.g_vertical;
  r->g[1] = out.g_lateral;
  r->g[2] = out.g_longitudinal;
  r->g_error[0] = out.g_vertical_error;
  r->g_error[1] = out.g_lateral_error;
  r->g_error[2] = out.g_longitudinal_error;
  if (report_add_section(&a->report, (report_section){rider_report_json,
                                                            rider_report_summary, r}))
    return -1;
  if (r->vehicle_used == VEHICLE_GROUND &&
      (ground_report_compute(r, &r->ground) ||
       report_add_section(&a->report, (report_section){ground_report_json,
                                                             ground_report_summary,
                                                             &r->ground})))
    return -1;
  r->up = out.up;
  r->left = out.left;
  return 0;
}
