/* cmd_euler.c -- `frenetkit euler`: Euler angles to a rotation (matrix,
 * quaternion, axis-angle) and back (Section 23.6, frenetkit/euler.h). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "args.h"
#include "commands.h"
#include "frenetkit/euler.h"
#include "frenetkit/mat3.h"
#include "frenetkit/quat.h"
#include "frenetkit/so3.h"


/* How far from SO(3) a --matrix may be (fk_so3_residual): entries typed
 * with 10 significant digits are off by <= 5e-11 relative each, so the
 * 3-term sums of R^T R and the 6-term det are off by <= ~3e-10; 1e-9 accepts
 * such input and refuses anything that is visibly not a rotation. */
#define FK_EULER_CLI_SO3_TOL 1e-9

static const char help[] =
    "usage: frenetkit euler --seq SEQ [--fixed] (--deg A,B,C | --rad A,B,C |\n"
    "                       --matrix M00,M01,...,M22 | --quat A,B,C,D) [--json]\n"
    "\n"
    "Euler angles (Section 23.6). SEQ is one of the 12 axis sequences, e.g. zyx\n"
    "(case-insensitive): xyz xzy yxz yzx zxy zyx (three axes) or xyx xzx yxy yzy\n"
    "zxz zyz (first = third). The angles A, B, C are in the order of SEQ: rotate\n"
    "by A about SEQ[0], then B about SEQ[1], then C about SEQ[2], counterclockwise.\n"
    "\n"
    "  --seq SEQ      the axis sequence (required)\n"
    "  --fixed        about the fixed axes of the original frame; default: about\n"
    "                 the moving (body) axes, as the chapter's aircraft (23.40):\n"
    "                 zyx moving gives R = Rz(A) Ry(B) Rx(C), fixed Rx(C) Ry(B) Rz(A)\n"
    "  --deg A,B,C    angles in degrees: print the matrix, quaternion, axis-angle\n"
    "  --rad A,B,C    the same in radians\n"
    "  --matrix ...   a rotation, 9 numbers row by row: print its Euler angles\n"
    "                 (refused if its distance from SO(3) exceeds 1e-9)\n"
    "  --quat A,B,C,D the rotation R[a + b i + c j + d k] (any nonzero norm)\n"
    "  --json         one JSON object on stdout, numbers to 17 digits:\n"
    "                 angles in: {\"matrix\": 3 rows, \"quaternion\": [a,b,c,d],\n"
    "                 \"axis\": [x,y,z] or null, \"angle_deg\", ...}; rotation in:\n"
    "                 {\"angles_deg\": [A,B,C], \"angles_rad\", \"gimbal_lock\", ...}\n"
    "\n"
    "Decomposed angles: A, C in (-180, 180]; B in [-90, 90] (three axes) or\n"
    "[0, 180] (first = third). At gimbal lock (B = +-90, or 0 / 180) only A +- C\n"
    "is determined: C is set to 0, the lock is reported, and the angles still\n"
    "reproduce the rotation. The quaternion printed has a >= 0.\n"
    "Text output has 15 significant digits.\n"
    "exit status: 0 success, 1 failure (a matrix that is not a rotation, a\n"
    "quaternion of norm 0), 2 usage error.\n";

typedef enum input_kind { IN_NONE, IN_DEG, IN_RAD, IN_MATRIX, IN_QUAT } input_kind;

typedef struct options {
  fk_euler_seq seq;
  int have_seq, json;
  fk_euler_frame frame;
  input_kind kind;
  const char *input_opt, *input_value;
  double v[9];
} options;

static int parse_options(int argc, char **argv, options *o) {
  int i;
  for (i = 1; i < argc; i++) {
    const char *a = argv[i], *v;
    input_kind k = IN_NONE;
    int n = 0;
    if (!strcmp(a, "--seq")) {
      if (!(v = option_value(argc, argv, &i))) return -1;
      if (fk_euler_seq_parse(v, &o->seq)) {
        message_error("--seq '%s' is not one of xyz xzy yxz yzx zxy zyx xyx xzx yxy "
                     "yzy zxz zyz", v);
        return -1;
      }
      o->have_seq = 1;
      continue;
    }
    if (!strcmp(a, "--fixed")) {
      o->frame = FK_EULER_FIXED;
      continue;
    }
    if (!strcmp(a, "--json")) {
      o->json = 1;
      continue;
    }
    if (!strcmp(a, "--deg")) k = IN_DEG, n = 3;
    else if (!strcmp(a, "--rad")) k = IN_RAD, n = 3;
    else if (!strcmp(a, "--matrix")) k = IN_MATRIX, n = 9;
    else if (!strcmp(a, "--quat")) k = IN_QUAT, n = 4;
    else {
      message_error("unknown option '%s' (try 'frenetkit euler --help')", a);
      return -1;
    }
    if (o->kind != IN_NONE) {
      message_error("%s: only one of --deg, --rad, --matrix, --quat may be given "
                   "(already %s)", a, o->input_opt);
      return -1;
    }
    if (!(v = option_value(argc, argv, &i)) || cli_parse_list(a, v, o->v, n))
      return -1;
    o->kind = k;
    o->input_opt = a;
    o->input_value = v;
  }
  if (!o->have_seq) {
    message_error("no --seq given (e.g. --seq zyx; try 'frenetkit euler --help')");
    return -1;
  }
  if (o->kind == IN_NONE) {
    message_error("no input: give one of --deg, --rad, --matrix, --quat");
    return -1;
  }
  return 0;
}

static void print_matrix_json(fk_mat3 R) {
  int i;
  printf("[");
  for (i = 0; i < 3; i++)
    printf("%s[%.17g, %.17g, %.17g]", i ? ", " : "", R.m[i][0], R.m[i][1], R.m[i][2]);
  printf("]");
}

static const char *frame_name(fk_euler_frame f) {
  return f == FK_EULER_FIXED ? "fixed" : "moving";
}

/* "Rz(A) Ry(B) Rx(C)" for the matrix product of the convention. */
static void print_product(const options *o, const double deg[3]) {
  const char *ax = "xyz";
  int k, idx;
  for (k = 0; k < 3; k++) {
    idx = o->frame == FK_EULER_MOVING ? k : 2 - k;
    printf("%sR%c(%.15g)", k ? " " : "", ax[o->seq.axis[idx]], deg[idx]);
  }
}

static int forward(const options *o) {
  double ang[3], deg[3], angle;
  char name[4];
  int k, has_axis;
  fk_mat3 R;
  fk_quat q;
  fk_vec3 axis;
  for (k = 0; k < 3; k++) {
    ang[k] = o->kind == IN_DEG ? o->v[k] * (FK_PI / 180) : o->v[k];
    deg[k] = o->kind == IN_DEG ? o->v[k] : o->v[k] * (180 / FK_PI);
  }
  fk_euler_seq_name(o->seq, name);
  R = fk_euler_to_mat3(o->seq, o->frame, ang);
  q = fk_quat_canonical(fk_euler_to_quat(o->seq, o->frame, ang));
  has_axis = fk_quat_axis_angle(q, &axis, &angle);
  if (o->json) {
    printf("{\"sequence\": \"%s\", \"axes\": \"%s\", \"angles_deg\": [%.17g, %.17g, %.17g], "
           "\"angles_rad\": [%.17g, %.17g, %.17g], \"matrix\": ",
           name, frame_name(o->frame), deg[0], deg[1], deg[2], ang[0], ang[1], ang[2]);
    print_matrix_json(R);
    printf(", \"quaternion\": [%.17g, %.17g, %.17g, %.17g], \"axis\": ", q.a, q.b, q.c, q.d);
    if (has_axis) printf("[%.17g, %.17g, %.17g]", axis.x, axis.y, axis.z);
    else printf("null");
    printf(", \"angle_deg\": %.17g, \"angle_rad\": %.17g}\n", angle * (180 / FK_PI), angle);
    return CLI_EXIT_OK;
  }
  printf("%s about %s axes: R = ", name, frame_name(o->frame));
  print_product(o, deg);
  printf("  (degrees)\nmatrix (its columns are the rotated axes)\n");
  for (k = 0; k < 3; k++) printf("  %22.15g %22.15g %22.15g\n", R.m[k][0], R.m[k][1], R.m[k][2]);
  printf("quaternion %.15g, %.15g, %.15g, %.15g  (a + b i + c j + d k, a >= 0)\n", q.a, q.b,
         q.c, q.d);
  if (has_axis) printf("axis       %.15g, %.15g, %.15g\n", axis.x, axis.y, axis.z);
  else puts("axis       none (the identity rotation)");
  printf("angle      %.15g deg (%.15g rad)\n", angle * (180 / FK_PI), angle);
  return CLI_EXIT_OK;
}

static int inverse(const options *o) {
  double ang[3], deg[3], so3 = 0, recon;
  char name[4];
  int k, lock;
  fk_mat3 R;
  if (o->kind == IN_MATRIX) {
    for (k = 0; k < 9; k++) R.m[k / 3][k % 3] = o->v[k];
    so3 = fk_so3_residual(R);
    if (!(so3 <= FK_EULER_CLI_SO3_TOL)) {
      message_error("--matrix is not a rotation: its distance from SO(3) (max of "
                   "|R^T R - I| and |det R - 1|) is %.3g, above the tolerance %.0e",
                   so3, FK_EULER_CLI_SO3_TOL);
      return CLI_EXIT_FAILURE;
    }
  } else {
    fk_quat q = fk_quat_make(o->v[0], o->v[1], o->v[2], o->v[3]);
    if (!(fk_quat_norm(q) > 0)) {
      message_error("--quat '%s' has norm 0: it represents no rotation", o->input_value);
      return CLI_EXIT_FAILURE;
    }
    R = fk_quat_to_mat3(q);
  }
  lock = fk_euler_from_mat3(o->seq, o->frame, R, ang);
  if (lock < 0) { /* cannot happen for finite, checked input */
    message_error("the decomposition failed");
    return CLI_EXIT_FAILURE;
  }
  recon = fk_mat3_max_abs(fk_mat3_sub(fk_euler_to_mat3(o->seq, o->frame, ang), R));
  for (k = 0; k < 3; k++) deg[k] = ang[k] * (180 / FK_PI);
  fk_euler_seq_name(o->seq, name);
  if (o->json) {
    printf("{\"sequence\": \"%s\", \"axes\": \"%s\", \"angles_deg\": [%.17g, %.17g, %.17g], "
           "\"angles_rad\": [%.17g, %.17g, %.17g], \"gimbal_lock\": %s, "
           "\"so3_residual\": %.17g, \"reconstruction_error\": %.17g}\n",
           name, frame_name(o->frame), deg[0], deg[1], deg[2], ang[0], ang[1], ang[2],
           lock ? "true" : "false", so3, recon);
    return CLI_EXIT_OK;
  }
  printf("%s about %s axes: R = ", name, frame_name(o->frame));
  print_product(o, deg);
  printf("  (degrees)\n");
  printf("angles      %.15g, %.15g, %.15g deg\n", deg[0], deg[1], deg[2]);
  printf("angles_rad  %.15g, %.15g, %.15g\n", ang[0], ang[1], ang[2]);
  if (lock)
    printf("gimbal lock yes: only the combination of the first and third angles is "
           "determined; the third is set to 0\n");
  else
    printf("gimbal lock no\n");
  printf("max |R(angles) - R| %.3g\n", recon);
  return CLI_EXIT_OK;
}

int cmd_euler(int argc, char **argv) {
  options o;
  int i;
  for (i = 1; i < argc; i++)
    if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
      fputs(help, stdout);
      return CLI_EXIT_OK;
    }
  memset(&o, 0, sizeof o);
  o.frame = FK_EULER_MOVING;
  if (parse_options(argc, argv, &o)) return CLI_EXIT_USAGE;
  if (o.kind == IN_DEG || o.kind == IN_RAD) return forward(&o);
  return inverse(&o);
}
