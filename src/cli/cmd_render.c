/* frenetkit render DIR/NAME: pictures of an analysis's ParaView scene,
 * made by pvbatch running DIR/NAME_scene.py (scene.h) under xvfb-run when
 * there is no display. Every picture is written to a temporary name and
 * renamed when pvbatch has succeeded (output_set.h); the movie's frames go to
 * a temporary folder renamed the same way. */
#define _POSIX_C_SOURCE 200809L
#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "args.h"
#include "commands.h"
#include "output_set.h"

static const char help[] =
    "usage: frenetkit render DIR/NAME [--png FILE] [--size WxH] [--movie [--frames N]]\n"
    "\n"
    "Runs pvbatch on DIR/NAME_scene.py (written by analyze, track, geodesic,\n"
    "rhumb, aircraft) and writes the scene's three views side by side as a\n"
    "PNG, and the chart of curvature and torsion against t (with their error\n"
    "bars) as DIR/NAME_chart.png. Without a display it runs pvbatch under\n"
    "xvfb-run. pvbatch and xvfb-run are looked up on PATH.\n"
    "\n"
    "  --png FILE    the layout's picture (default DIR/NAME.png)\n"
    "  --size WxH    pixels of each picture, 16..8192 each (default 1800x600)\n"
    "  --movie       also the animation's frames DIR/NAME_movie/frame_0000.png ...\n"
    "  --frames N    number of movie frames, 1..10000 (default 60)\n";

enum { SIZE_MIN = 16, SIZE_MAX = 8192 };

typedef struct render_options {
  const char *target, *png;
  long width, height;
  int movie;
  size_t frames;
} render_options;

/* "WxH" with both whole numbers in [SIZE_MIN, SIZE_MAX]. */
static int parse_wxh(const char *s, long *w, long *h) {
  char *end;
  errno = 0;
  if (*s < '0' || *s > '9') return -1;
  *w = strtol(s, &end, 10);
  if (errno || *end != 'x' || end[1] < '0' || end[1] > '9') return -1;
  *h = strtol(end + 1, &end, 10);
  if (errno || *end) return -1;
  return *w >= SIZE_MIN && *w <= SIZE_MAX && *h >= SIZE_MIN && *h <= SIZE_MAX ? 0 : -1;
}

/* 1 to go on, CLI_EXIT_OK after --help, CLI_EXIT_USAGE after a message. */
static int parse(int argc, char **argv, render_options *o) {
  *o = (render_options){.width = 1800, .height = 600, .frames = 60};
  int frames_given = 0;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i], *v;
    if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
      fputs(help, stdout);
      return CLI_EXIT_OK;
    } else if (!strcmp(a, "--png")) {
      if (!(v = option_value(argc, argv, &i))) return CLI_EXIT_USAGE;
      if (!*v) {
        message_error("--png '' names no file");
        return CLI_EXIT_USAGE;
      }
      o->png = v;
    } else if (!strcmp(a, "--size")) {
      if (!(v = option_value(argc, argv, &i))) return CLI_EXIT_USAGE;
      if (parse_wxh(v, &o->width, &o->height)) {
        message_error("--size '%s' is not WxH with W and H whole numbers in %d..%d", v,
                     SIZE_MIN, SIZE_MAX);
        return CLI_EXIT_USAGE;
      }
    } else if (!strcmp(a, "--movie")) {
      o->movie = 1;
    } else if (!strcmp(a, "--frames")) {
      if (!(v = option_value(argc, argv, &i)) || parse_size(a, v, 1, 10000, &o->frames))
        return CLI_EXIT_USAGE;
      frames_given = 1;
    } else if (a[0] == '-' && a[1]) {
      message_error("unknown option '%s'", a);
      return CLI_EXIT_USAGE;
    } else if (o->target) {
      message_error("one DIR/NAME only ('%s' and '%s')", o->target, a);
      return CLI_EXIT_USAGE;
    } else {
      o->target = a;
    }
  }
  if (!o->target) {
    message_error("which analysis? (frenetkit render DIR/NAME; see --help)");
    return CLI_EXIT_USAGE;
  }
  if (frames_given && !o->movie) {
    message_error("--frames needs --movie");
    return CLI_EXIT_USAGE;
  }
  return 1;
}

/* PATH's first executable `name` into out; 0, or -1 if there is none. */
static int find_on_path(const char *name, char *out, size_t size) {
  const char *path = getenv("PATH");
  if (!path) return -1;
  for (const char *p = path;; p++) {
    const char *colon = strchr(p, ':');
    size_t len = colon ? (size_t)(colon - p) : strlen(p);
    struct stat st;
    /* An empty entry is the current folder (POSIX). */
    if ((size_t)snprintf(out, size, "%.*s%s%s", (int)len, len ? p : ".", "/", name) < size &&
        stat(out, &st) == 0 && S_ISREG(st.st_mode) && access(out, X_OK) == 0)
      return 0;
    if (!colon) return -1;
    p = colon;
  }
}

/* Split "DIR/NAME" (or "NAME": DIR is ".") into its parts. 0, or -1 after a
 * message if they do not fit. */
static int split(const char *target, char *dir, char *name, size_t size) {
  const char *slash = strrchr(target, '/');
  int n = slash ? snprintf(dir, size, "%.*s", (int)(slash - target ? slash - target : 1), target)
                : snprintf(dir, size, ".");
  const char *base = slash ? slash + 1 : target;
  if (n < 0 || (size_t)n >= size || (size_t)snprintf(name, size, "%s", base) >= size) {
    message_error("'%s': path too long", target);
    return -1;
  }
  if (!*base) {
    message_error("'%s' names a folder, not an analysis (DIR/NAME)", target);
    return -1;
  }
  return 0;
}

/* Remove a movie folder: its frame_NNNN.png files, then the folder (which
 * fails if anything else is in it: nothing but frames is ever deleted). */
static int remove_movie_dir(const char *dir) {
  DIR *d = opendir(dir);
  if (!d) return errno == ENOENT ? 0 : -1;
  struct dirent *e;
  char path[OUT_PATH_MAX];
  while ((e = readdir(d))) {
    unsigned k;
    char tail[8];
    if (sscanf(e->d_name, "frame_%4u%7s", &k, tail) == 2 && !strcmp(tail, ".png") &&
        strlen(e->d_name) == 14 &&
        (size_t)snprintf(path, sizeof path, "%s/%s", dir, e->d_name) < sizeof path)
      remove(path);
  }
  closedir(d);
  return rmdir(dir);
}

/* Run argv (argv[0] a full path) with stdout sent to stderr, so that our
 * stdout holds only the "wrote" lines. Returns its exit status, or -1
 * after a message. */
static int run(char *const *argv) {
  fflush(stdout);
  fflush(stderr);
  pid_t pid = fork();
  if (pid < 0) {
    message_error("cannot start %s: %s", argv[0], strerror(errno));
    return -1;
  }
  if (pid == 0) {
    dup2(STDERR_FILENO, STDOUT_FILENO);
    execv(argv[0], argv);
    fprintf(stderr, "frenetkit render: cannot run %s: %s\n", argv[0], strerror(errno));
    _exit(127);
  }
  int status;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) {
      message_error("waiting for %s: %s", argv[0], strerror(errno));
      return -1;
    }
  if (WIFSIGNALED(status)) {
    message_error("%s was killed by signal %d", argv[0], WTERMSIG(status));
    return -1;
  }
  return WEXITSTATUS(status);
}

static double seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int cmd_render(int argc, char **argv) {
  render_options o;
  int rc = parse(argc, argv, &o);
  if (rc != 1) return rc;
  static char dir[OUT_PATH_MAX], name[OUT_PATH_MAX], scene[OUT_PATH_MAX], pvbatch[OUT_PATH_MAX],
      xvfb[OUT_PATH_MAX], png_dir[OUT_PATH_MAX], png_name[OUT_PATH_MAX], chart[OUT_PATH_MAX],
      movie[OUT_PATH_MAX], movie_tmp[OUT_PATH_MAX], size_w[16], size_h[16], frames[24];
  struct stat st;
  if (split(o.target, dir, name, sizeof dir)) return CLI_EXIT_FAILURE;
  if ((size_t)snprintf(scene, sizeof scene, "%s_scene.py", o.target) >= sizeof scene ||
      stat(scene, &st) != 0 || !S_ISREG(st.st_mode)) {
    message_error("no scene '%s' (analyze, track, geodesic, rhumb and aircraft write it: "
                 "frenetkit analyze CURVE -o DIR)", scene);
    return CLI_EXIT_FAILURE;
  }
  if (find_on_path("pvbatch", pvbatch, sizeof pvbatch)) {
    message_error("pvbatch not found on PATH (Debian: apt-get install paraview python3-paraview)");
    return CLI_EXIT_FAILURE;
  }
  const char *display = getenv("DISPLAY");
  int headless = !display || !*display;
  if (headless && find_on_path("xvfb-run", xvfb, sizeof xvfb)) {
    message_error("no DISPLAY and xvfb-run not found on PATH (Debian: apt-get install xvfb)");
    return CLI_EXIT_FAILURE;
  }
  if (o.png) {
    if (split(o.png, png_dir, png_name, sizeof png_dir)) return CLI_EXIT_FAILURE;
  } else if ((size_t)snprintf(png_dir, sizeof png_dir, "%s", dir) >= sizeof png_dir ||
             (size_t)snprintf(png_name, sizeof png_name, "%s.png", name) >= sizeof png_name) {
    message_error("'%s': path too long", o.target);
    return CLI_EXIT_FAILURE;
  }
  if ((size_t)snprintf(chart, sizeof chart, "%s_chart.png", name) >= sizeof chart ||
      (size_t)snprintf(movie, sizeof movie, "%s/%s_movie", dir, name) >= sizeof movie ||
      (size_t)snprintf(movie_tmp, sizeof movie_tmp, "%s/.%s_movie.partial.%ld", dir, name,
                       (long)getpid()) >= sizeof movie_tmp) {
    message_error("'%s': path too long", o.target);
    return CLI_EXIT_FAILURE;
  }
  output_set set = {0};
  const char *png_tmp, *chart_tmp;
  if (output_set_prepare_dir(png_dir) || !(png_tmp = output_set_add(&set, png_dir, png_name)) ||
      !(chart_tmp = output_set_add(&set, dir, chart)))
    return CLI_EXIT_FAILURE;
  if (o.movie && mkdir(movie_tmp, 0777) != 0) {
    message_error("cannot create '%s': %s", movie_tmp, strerror(errno));
    return CLI_EXIT_FAILURE;
  }
  snprintf(size_w, sizeof size_w, "%ld", o.width);
  snprintf(size_h, sizeof size_h, "%ld", o.height);
  snprintf(frames, sizeof frames, "%zu", o.frames);
  char *args[24];
  int n = 0;
  if (headless) {
    /* -noreset: without it the X server sometimes resets when pvbatch
     * closes its first connection, and pvbatch aborts. */
    args[n++] = xvfb;
    args[n++] = "-a";
    args[n++] = "-s";
    args[n++] = "-screen 0 1024x768x24 -noreset";
  }
  args[n++] = pvbatch;
  args[n++] = scene;
  args[n++] = "--png";
  args[n++] = (char *)png_tmp;
  args[n++] = "--chart";
  args[n++] = (char *)chart_tmp;
  args[n++] = "--size";
  args[n++] = size_w;
  args[n++] = size_h;
  if (o.movie) {
    args[n++] = "--movie";
    args[n++] = movie_tmp;
    args[n++] = "--frames";
    args[n++] = frames;
  }
  if (isatty(STDERR_FILENO)) args[n++] = "--progress";
  args[n] = NULL;
  double start = seconds();
  int status = run(args);
  double took = seconds() - start;
  rc = CLI_EXIT_FAILURE;
  if (status != 0) {
    if (status > 0)
      message_error("pvbatch failed on '%s' (exit status %d)", scene, status);
    goto done;
  }
  if (stat(png_tmp, &st) != 0 || stat(chart_tmp, &st) != 0) {
    message_error("pvbatch succeeded on '%s' but wrote no picture", scene);
    goto done;
  }
  if (o.movie && remove_movie_dir(movie) != 0) {
    message_error("cannot replace '%s': %s (only frame_NNNN.png files are removed)", movie,
                 strerror(errno));
    goto done;
  }
  int staged = set.n; /* commit empties the set but keeps the names */
  if (output_set_commit(&set)) goto done;
  for (int i = 0; i < staged; i++) printf("wrote %s\n", set.final_path[i]);
  if (o.movie) {
    if (rename(movie_tmp, movie) != 0) {
      message_error("cannot rename to '%s': %s", movie, strerror(errno));
      goto done;
    }
    printf("wrote %s/frame_0000.png .. frame_%04zu.png\n", movie, o.frames - 1);
  }
  printf("rendered %ldx%ld in %.1f s\n", o.width, o.height, took);
  rc = CLI_EXIT_OK;
done:
  output_set_abort(&set);
  if (o.movie && rc != CLI_EXIT_OK) remove_movie_dir(movie_tmp);
  return rc;
}
