#define _POSIX_C_SOURCE 200809L /* sysconf */
/* frenetkit: the command line. Help goes to stdout, errors to stderr;
 * exit 0 success, 1 failure, 2 usage error. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "args.h"
#include "frenetkit/threads.h"
#include "progress.h"
#include "commands.h"

static const char usage[] =
    "usage: frenetkit COMMAND [OPTIONS]\n"
    "\n"
    "Frenet frames, curvature and torsion with error bars, and rotation\n"
    "curves in SO(3), written for ParaView.\n"
    "\n"
    "commands:\n"
    "  list       the curve catalog, with parameters, defaults and ranges\n"
    "  analyze    sample a curve into frames: CURVE.vtp, CURVE_tube.vtp, CURVE.json,\n"
    "             and its Frenet rotation curve\n"
    "  rotation-curve  gamma(t) = expA[alpha(t)] for alpha in B3(pi), by name\n"
    "  surface    x(u, v) = gamma(u) beta(v), the chapter's figures or any pair\n"
    "  euler      Euler angles in all 12 sequences, to and from matrices and quaternions\n"
    "  quat       a quaternion calculator (products, conjugates, rotations)\n"
    "  verify     check every computable claim of the chapter, one row each\n"
    "  track      a measured track (x,y,z / lat,lon,h / NoLimits 2 CSV) into frames and g-forces\n"
    "  geodesic   the geodesic between two points of the WGS84 ellipsoid, analysed as a curve\n"
    "  rhumb      the rhumb line (constant heading) between two points, analysed as a curve\n"
    "  aircraft   the chapter's aircraft (section 23.6): Heathrow 27L to Paris, with attitude\n"
    "  render     pictures of an analysis's ParaView scene (DIR/NAME_scene.py) with pvbatch\n"
    "\n"
    "frenetkit COMMAND --help describes a command.\n"
    "exit status: 0 success, 1 failure, 2 usage error.\n";

static const struct { const char *name; int (*run)(int, char **); } commands[] = {
    {"list", cmd_list},
    {"analyze", cmd_analyze},
    {"rotation-curve", cmd_rotation_curve},
    {"surface", cmd_surface},
    {"euler", cmd_euler},
    {"quat", cmd_quat},
    {"verify", cmd_verify},
    {"track", cmd_track},
    {"geodesic", cmd_geodesic},
    {"rhumb", cmd_rhumb},
    {"aircraft", cmd_aircraft},
    {"render", cmd_render},
};

/* The frames' threads (threads.h): FRENETKIT_THREADS if it is a number,
 * else the online processors. */
static int threads_wanted(void) {
  const char *env = getenv("FRENETKIT_THREADS");
  long t = env ? strtol(env, NULL, 10) : sysconf(_SC_NPROCESSORS_ONLN);
  return t < 1 ? 1 : t > FK_THREADS_MAX ? FK_THREADS_MAX : (int)t;
}

int main(int argc, char **argv) {
  message_hook(progress_erase); /* a message gets a line of its own */
  fk_threads_set(threads_wanted());
  if (argc < 2) {
    fputs(usage, stderr);
    return CLI_EXIT_USAGE;
  }
  if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help")) {
    fputs(usage, stdout);
    return CLI_EXIT_OK;
  }
  if (!strcmp(argv[1], "--version")) {
    puts("frenetkit " FK_VERSION);
    return CLI_EXIT_OK;
  }
  for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
    if (!strcmp(argv[1], commands[i].name)) {
      message_command(commands[i].name);
      return commands[i].run(argc - 1, argv + 1);
    }
  message_error("unknown command '%s' (try 'frenetkit --help')", argv[1]);
  return CLI_EXIT_USAGE;
}
