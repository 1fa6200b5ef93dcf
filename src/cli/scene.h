/* scene.h -- the ParaView scene script of an analysis, DIR/BASE_scene.py.
 *
 * The script is the template src/cli/scene_template.py (embedded at build
 * time) with BASE filled in as a Python string literal. It finds its data
 * files (BASE.vtp, BASE_tube.vtp, BASE_columns.vtp, BASE_ball.vtp,
 * BASE_sphere.vtp) next to itself, so the folder can be moved; run as
 * `paraview --script=DIR/BASE_scene.py` it builds three views (the tube by
 * curvature with the frame T, N, B; the indicatrices on the unit sphere; the
 * rotation vectors in the ball B3(pi)) and a time slider that moves the
 * frame; under pvbatch it takes --png, --size, --chart, --movie, --frames
 * (used by `frenetkit render`). */
#ifndef CLI_SCENE_H
#define CLI_SCENE_H

#include <stddef.h>

/* Write the scene script for base name `base` (any bytes but NUL: quotes,
 * backslashes and non-ASCII are escaped) to `path`. Returns 0, or -1 with
 * "cannot write 'PATH': reason" in err (err_size bytes, NUL-terminated). */
int scene_write(const char *path, const char *base, char *err, size_t err_size);

#endif
