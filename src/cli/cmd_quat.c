/* cmd_quat.c -- `frenetkit quat`: a quaternion calculator for checking the
 * chapter's exercises by hand. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "args.h"
#include "commands.h"
#include "frenetkit/mat3.h"
#include "frenetkit/quat.h"
#include "frenetkit/vec3.h"


static const char help[] =
    "usage: frenetkit quat [--json] OP ARGS...\n"
    "\n"
    "A quaternion calculator. A quaternion Q is written a,b,c,d for\n"
    "a + b i + c j + d k (scalar first, (23.15)); a vector V is x,y,z.\n"
    "\n"
    "  mul Q1 Q2 [Q3...]      the Hamilton product Q1 Q2 ... (left to right)\n"
    "  conj Q                 a - b i - c j - d k\n"
    "  inverse Q              conj(Q) / |Q|^2\n"
    "  norm Q                 |Q|\n"
    "  unit Q                 Q / |Q|\n"
    "  rotate Q V             R[Q] V = Im(Q V conj(Q)) / |Q|^2 (23.24)\n"
    "  matrix Q               the matrix of R[Q] ((23.32) divided by |Q|^2)\n"
    "  axis-angle Q           R[Q] as the rotation by angle = 2 atan2(|Im Q|, Re Q)\n"
    "                         in [0, 360] degrees about Im Q / |Im Q| (Theorem 23.11)\n"
    "  from-axis-angle V DEG  cos(DEG/2) + sin(DEG/2) V/|V|\n"
    "\n"
    "  --json   one JSON object on stdout: {\"op\", and \"quaternion\": [a,b,c,d],\n"
    "           \"norm\", \"vector\": [x,y,z], \"matrix\": 3 rows, or \"axis\" (null for\n"
    "           the identity) with \"angle_deg\" and \"angle_rad\"}, numbers to 17 digits\n"
    "\n"
    "Text output has 15 significant digits. Any nonzero Q defines a rotation.\n"
    "exit status: 0 success, 1 failure (a quaternion of norm 0 where a rotation or\n"
    "an inverse is needed; a zero axis), 2 usage error.\n";

static void print_num(double x) { printf("%.17g", x); }

static void print_quat_json(fk_quat q) {
  printf("[%.17g, %.17g, %.17g, %.17g]", q.a, q.b, q.c, q.d);
}

static void print_quat_text(fk_quat q) {
  printf("%.15g, %.15g, %.15g, %.15g   (= %.15g %c %.15g i %c %.15g j %c %.15g k)\n", q.a,
         q.b, q.c, q.d, q.a, signbit(q.b) ? '-' : '+', fabs(q.b), signbit(q.c) ? '-' : '+',
         fabs(q.c), signbit(q.d) ? '-' : '+', fabs(q.d));
}

static int parse_quat(const char *what, const char *s, fk_quat *q) {
  double v[4];
  if (cli_parse_list(what, s, v, 4)) return -1;
  *q = fk_quat_make(v[0], v[1], v[2], v[3]);
  return 0;
}

static int parse_vec(const char *what, const char *s, fk_vec3 *w) {
  double v[3];
  if (cli_parse_list(what, s, v, 3)) return -1;
  *w = fk_vec3_make(v[0], v[1], v[2]);
  return 0;
}

/* A rotation or an inverse needs |q| > 0 (and finite: components are
 * finite, but their squares could overflow only through fk_quat_norm's
 * scaling, which it avoids, so norm is finite). */
static int need_nonzero(const char *op, const char *s, fk_quat q) {
  if (!(fk_quat_norm(q) > 0)) {
    message_error("%s: quaternion '%s' has norm 0: it has no inverse and represents "
                 "no rotation", op, s);
    return -1;
  }
  return 0;
}

int cmd_quat(int argc, char **argv) {
  const char *args[64];
  int nargs = 0, json = 0, i, want;
  const char *op;
  fk_quat q, r;
  for (i = 1; i < argc; i++) {
    if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
      fputs(help, stdout);
      return CLI_EXIT_OK;
    }
  }
  for (i = 1; i < argc; i++) {
    const char *a = argv[i];
    if (!strcmp(a, "--json")) {
      json = 1;
    } else if (a[0] == '-' && a[1] == '-') {
      message_error("unknown option '%s' (try 'frenetkit quat --help')", a);
      return CLI_EXIT_USAGE;
    } else if (nargs < (int)(sizeof args / sizeof args[0])) {
      args[nargs++] = a;
    } else {
      message_error("too many arguments (at most %d)", (int)(sizeof args / sizeof args[0]));
      return CLI_EXIT_USAGE;
    }
  }
  if (nargs == 0) {
    message_error("no operation given (try 'frenetkit quat --help')");
    return CLI_EXIT_USAGE;
  }
  op = args[0];
  if (!strcmp(op, "mul")) want = -2;
  else if (!strcmp(op, "conj") || !strcmp(op, "inverse") || !strcmp(op, "norm") ||
           !strcmp(op, "unit") || !strcmp(op, "matrix") || !strcmp(op, "axis-angle"))
    want = 1;
  else if (!strcmp(op, "rotate") || !strcmp(op, "from-axis-angle")) want = 2;
  else {
    message_error("unknown operation '%s' (try 'frenetkit quat --help')", op);
    return CLI_EXIT_USAGE;
  }
  if ((want > 0 && nargs - 1 != want) || (want < 0 && nargs - 1 < -want)) {
    message_error("%s takes %s%d argument%s, got %d", op, want < 0 ? "at least " : "",
                 want < 0 ? -want : want, (want == 1 ? "" : "s"), nargs - 1);
    return CLI_EXIT_USAGE;
  }

  if (!strcmp(op, "from-axis-angle")) {
    fk_vec3 axis;
    double deg;
    if (parse_vec("from-axis-angle: axis", args[1], &axis) ||
        parse_double("from-axis-angle: angle", args[2], &deg))
      return CLI_EXIT_USAGE;
    if (!(fk_vec3_norm(axis) > 0)) {
      message_error("from-axis-angle: axis '%s' is zero: it has no direction", args[1]);
      return CLI_EXIT_FAILURE;
    }
    r = fk_quat_from_axis_angle(axis, deg * (FK_PI / 180));
    goto print_quat;
  }
  if (parse_quat(op, args[1], &q)) return CLI_EXIT_USAGE;

  if (!strcmp(op, "mul")) {
    r = q;
    for (i = 2; i < nargs; i++) {
      fk_quat p;
      if (parse_quat(op, args[i], &p)) return CLI_EXIT_USAGE;
      r = fk_quat_mul(r, p);
    }
    goto print_quat;
  }
  if (!strcmp(op, "conj")) {
    r = fk_quat_conj(q);
    goto print_quat;
  }
  if (!strcmp(op, "norm")) {
    double n = fk_quat_norm(q);
    if (json) {
      printf("{\"op\": \"norm\", \"norm\": ");
      print_num(n);
      puts("}");
    } else {
      printf("norm %.15g\n", n);
    }
    return CLI_EXIT_OK;
  }
  if (need_nonzero(op, args[1], q)) return CLI_EXIT_FAILURE;
  if (!strcmp(op, "inverse")) {
    r = fk_quat_inv(q);
    goto print_quat;
  }
  if (!strcmp(op, "unit")) {
    (void)fk_quat_unit(q, &r);
    goto print_quat;
  }
  if (!strcmp(op, "rotate")) {
    fk_vec3 w, out;
    if (parse_vec("rotate: vector", args[2], &w)) return CLI_EXIT_USAGE;
    out = fk_quat_rotate(q, w);
    if (json)
      printf("{\"op\": \"rotate\", \"vector\": [%.17g, %.17g, %.17g]}\n", out.x, out.y, out.z);
    else
      printf("vector %.15g, %.15g, %.15g\n", out.x, out.y, out.z);
    return CLI_EXIT_OK;
  }
  if (!strcmp(op, "matrix")) {
    fk_mat3 R = fk_quat_to_mat3(q);
    if (json) {
      printf("{\"op\": \"matrix\", \"matrix\": [");
      for (i = 0; i < 3; i++)
        printf("%s[%.17g, %.17g, %.17g]", i ? ", " : "", R.m[i][0], R.m[i][1], R.m[i][2]);
      puts("]}");
    } else {
      puts("matrix");
      for (i = 0; i < 3; i++)
        printf("  %22.15g %22.15g %22.15g\n", R.m[i][0], R.m[i][1], R.m[i][2]);
    }
    return CLI_EXIT_OK;
  }
  /* axis-angle */
  {
    fk_vec3 axis;
    double angle;
    int has_axis = fk_quat_axis_angle(q, &axis, &angle);
    if (json) {
      printf("{\"op\": \"axis-angle\", \"axis\": ");
      if (has_axis) printf("[%.17g, %.17g, %.17g]", axis.x, axis.y, axis.z);
      else printf("null");
      printf(", \"angle_deg\": %.17g, \"angle_rad\": %.17g}\n", angle * (180 / FK_PI), angle);
    } else {
      if (has_axis) printf("axis  %.15g, %.15g, %.15g\n", axis.x, axis.y, axis.z);
      else puts("axis  none (the identity rotation)");
      printf("angle %.15g deg (%.15g rad)\n", angle * (180 / FK_PI), angle);
    }
    return CLI_EXIT_OK;
  }

print_quat:
  if (json) {
    printf("{\"op\": \"%s\", \"quaternion\": ", op);
    print_quat_json(r);
    puts("}");
  } else {
    printf("quaternion ");
    print_quat_text(r);
  }
  return CLI_EXIT_OK;
}
