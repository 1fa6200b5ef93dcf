/* test_vtk_writer.c -- the VTK adapter, driven from C as a user would.
 *
 * usage: test_vtk_writer OUTDIR
 *
 * Writes small .vtp files into OUTDIR (created if missing) whose every value
 * is a closed form of the point index i (see fill_sample below; the reader
 * side, check_vtk_writer.py, recomputes the same closed forms), and checks the
 * error paths of the API on the C side. Exit status = number of failures.
 *
 * The closed forms use only + - * / on small integers, which IEEE 754
 * rounds correctly, so C and numpy produce the same bits and the read-back
 * can compare exactly.
 */
#define _POSIX_C_SOURCE 200809L

#include "frenetkit/vtk/poly.h"
#include "frenetkit/vtk/poly_write.h"
#include "check.h"
#include "vtk_peer.h"

#include <dirent.h>
#include <errno.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

enum { NPTS = 101 };

static char outdir[4096];

static const char *out(const char *name)
{
    static char buf[8][4200];
    static int k;
    char *b = buf[k++ % 8];
    snprintf(b, sizeof buf[0], "%s/%s", outdir, name);
    return b;
}

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

/* Count directory entries of outdir whose name contains ".tmp.": the
 * temporaries of fk_vtk_poly_write, which must never be left behind. */
static int count_temporaries(void)
{
    DIR *d = opendir(outdir);
    struct dirent *e;
    int n = 0;
    if (!d)
        return -1;
    while ((e = readdir(d)) != NULL)
        if (strstr(e->d_name, ".tmp."))
            n++;
    closedir(d);
    return n;
}

/* The sample: NPTS points and the arrays documented in check_vtk_writer.py.
 * Returns the poly or NULL (after counting a failure). */
static fk_vtk_poly *fill_sample(int f32_points)
{
    fk_vtk_poly *p = fk_vtk_poly_create();
    int64_t *off, *con;
    double *f64, *nrm;
    float *f32;
    unsigned char *u8;
    int32_t *i32;
    int i, k;

    CHECK(p != NULL);
    if (!p)
        return NULL;
    if (f32_points) {
        float *x = fk_vtk_poly_points_f32(p, NPTS);
        CHECK(x != NULL);
        if (!x)
            goto fail;
        for (i = 0; i < NPTS; i++) {
            x[3 * i + 0] = (float)i / 8.0f;
            x[3 * i + 1] = -(float)i / 4.0f;
            x[3 * i + 2] = (float)(i * i) / 16.0f;
        }
    } else {
        double *x = fk_vtk_poly_points(p, NPTS);
        CHECK(x != NULL);
        if (!x)
            goto fail;
        for (i = 0; i < NPTS; i++) {
            x[3 * i + 0] = i / 7.0;
            x[3 * i + 1] = -i / 3.0;
            x[3 * i + 2] = (double)(i * i) / 16.0;
        }
    }
    CHECK(fk_vtk_poly_npoints(p) == NPTS);

    f64 = fk_vtk_poly_array_f64(p, "f64", 3);
    nrm = fk_vtk_poly_array_f64(p, "nrm", 3);
    f32 = fk_vtk_poly_array_f32(p, "f32", 1);
    u8 = fk_vtk_poly_array_u8(p, "u8", 2);
    i32 = fk_vtk_poly_array_i32(p, "i32", 1);
    CHECK(f64 && nrm && f32 && u8 && i32);
    if (!(f64 && nrm && f32 && u8 && i32))
        goto fail;
    for (i = 0; i < NPTS; i++) {
        for (k = 0; k < 3; k++) {
            f64[3 * i + k] = (i + 1.0) / (k + 3.0);
            nrm[3 * i + k] = (k == i % 3) ? 1.0 : 0.0;
        }
        f32[i] = (float)i / 8.0f;
        u8[2 * i + 0] = (unsigned char)((7 * i) % 256);
        u8[2 * i + 1] = (unsigned char)((7 * i + 1) % 256);
        i32[i] = i * i * 1000 - 5000000;
    }
    CHECK(fk_vtk_poly_set_normals(p, "nrm") == FK_VTK_OK);
    CHECK(fk_vtk_poly_set_scalars(p, "f32") == FK_VTK_OK);

    /* "rep" is allocated with 1 component, then replaced by 2 components:
     * the file must hold the second one only, and nrm/f32 keep their roles. */
    {
        double *r1 = fk_vtk_poly_array_f64(p, "rep", 1), *r2;
        CHECK(r1 != NULL);
        if (r1)
            for (i = 0; i < NPTS; i++)
                r1[i] = -1.0;
        r2 = fk_vtk_poly_array_f64(p, "rep", 2);
        CHECK(r2 != NULL);
        if (!r2)
            goto fail;
        for (i = 0; i < NPTS; i++) {
            r2[2 * i + 0] = i * 0.5;
            r2[2 * i + 1] = -i * 0.25;
        }
    }

    /* lines: one polyline through all points in order */
    CHECK(fk_vtk_poly_cells(p, FK_VTK_LINES, 1, NPTS, &off, &con) == FK_VTK_OK);
    if (!off || !con)
        goto fail;
    off[0] = 0;
    off[1] = NPTS;
    for (i = 0; i < NPTS; i++)
        con[i] = i;
    /* verts: every 10th point, one vertex cell each (11 cells) */
    CHECK(fk_vtk_poly_cells(p, FK_VTK_VERTS, 11, 11, &off, &con) == FK_VTK_OK);
    if (!off || !con)
        goto fail;
    for (i = 0; i <= 11; i++)
        off[i] = i;
    for (i = 0; i < 11; i++)
        con[i] = 10 * i;
    /* polys: 10 triangles (i, i+1, i+2) */
    CHECK(fk_vtk_poly_cells(p, FK_VTK_POLYS, 10, 30, &off, &con) == FK_VTK_OK);
    if (!off || !con)
        goto fail;
    for (i = 0; i <= 10; i++)
        off[i] = 3 * i;
    for (i = 0; i < 10; i++)
        for (k = 0; k < 3; k++)
            con[3 * i + k] = i + k;
    /* strips: one strip through points 0..19 */
    CHECK(fk_vtk_poly_cells(p, FK_VTK_STRIPS, 1, 20, &off, &con) == FK_VTK_OK);
    if (!off || !con)
        goto fail;
    off[0] = 0;
    off[1] = 20;
    for (i = 0; i < 20; i++)
        con[i] = i;
    return p;
fail:
    fk_vtk_poly_free(p);
    return NULL;
}

static void write_samples(void)
{
    static const struct {
        const char *file;
        fk_vtk_compression c;
        int level;
        int f32_points;
    } cases[] = {
        {"sample_none.vtp", FK_VTK_NONE, 0, 0},  {"sample_zlib.vtp", FK_VTK_ZLIB, 0, 0},
        {"sample_lz4.vtp", FK_VTK_LZ4, 0, 0},    {"sample_lzma.vtp", FK_VTK_LZMA, 0, 0},
        {"sample_zlib9.vtp", FK_VTK_ZLIB, 9, 0}, {"sample_lz4_1.vtp", FK_VTK_LZ4, 1, 0},
        {"sample_f32.vtp", FK_VTK_ZLIB, 0, 1},
    };
    size_t j;
    for (j = 0; j < sizeof cases / sizeof cases[0]; j++) {
        fk_vtk_poly *p = fill_sample(cases[j].f32_points);
        fk_vtk_status s;
        if (!p)
            continue;
        s = fk_vtk_poly_write(p, out(cases[j].file), cases[j].c, cases[j].level);
        if (s != FK_VTK_OK)
            fprintf(stderr, "write %s: %s\n", cases[j].file, fk_vtk_poly_error(p));
        CHECK(s == FK_VTK_OK);
        CHECK(fk_vtk_poly_status(p) == FK_VTK_OK);
        CHECK(strcmp(fk_vtk_poly_error(p), "") == 0);
        CHECK(exists(out(cases[j].file)));
        fk_vtk_poly_free(p);
    }
}

/* Writing over an existing file replaces it (the read-back sees the full
 * sample in overwrite.vtp, not the 2-point first version). */
static void test_overwrite(void)
{
    fk_vtk_poly *p = fk_vtk_poly_create();
    double *x = fk_vtk_poly_points(p, 2);
    CHECK(x != NULL);
    if (x) {
        x[0] = x[1] = x[2] = 0;
        x[3] = x[4] = x[5] = 1;
    }
    CHECK(fk_vtk_poly_write(p, out("overwrite.vtp"), FK_VTK_NONE, 0) == FK_VTK_OK);
    fk_vtk_poly_free(p);
    p = fill_sample(0);
    if (p)
        CHECK(fk_vtk_poly_write(p, out("overwrite.vtp"), FK_VTK_LZ4, 0) == FK_VTK_OK);
    fk_vtk_poly_free(p);
}

static void test_argument_errors(void)
{
    fk_vtk_poly *p = fk_vtk_poly_create();
    static int64_t junk[2];
    int64_t *off = &junk[0], *con = &junk[1]; /* non-NULL: must be reset */
    double *x;
    float *f;
    fk_vtk_compression c = FK_VTK_LZMA;

    /* NULL handles */
    fk_vtk_poly_free(NULL);
    CHECK(fk_vtk_poly_points(NULL, 3) == NULL);
    CHECK(fk_vtk_poly_array_u8(NULL, "a", 1) == NULL);
    CHECK(fk_vtk_poly_status(NULL) == FK_VTK_EINVAL);
    CHECK(fk_vtk_poly_error(NULL) != NULL && fk_vtk_poly_error(NULL)[0] != '\0');
    CHECK(fk_vtk_poly_write(NULL, out("null.vtp"), FK_VTK_NONE, 0) == FK_VTK_EINVAL);
    CHECK(fk_vtk_poly_npoints(NULL) == 0);
    CHECK(fk_vtk_poly_cells(NULL, FK_VTK_LINES, 1, 2, &off, &con) == FK_VTK_EINVAL);
    CHECK(off == NULL && con == NULL);

    CHECK(p != NULL);
    if (!p)
        return;
    /* arrays need points first */
    CHECK(fk_vtk_poly_array_f64(p, "a", 1) == NULL);
    CHECK(fk_vtk_poly_status(p) == FK_VTK_EINVAL);
    CHECK(strstr(fk_vtk_poly_error(p), "points first") != NULL);
    /* without points: an empty polydata */
    CHECK(fk_vtk_poly_write(p, out("nopoints.vtp"), FK_VTK_NONE, 0) == FK_VTK_OK);
    CHECK(exists(out("nopoints.vtp")));
    /* n == 0 and an n whose 3n overflows */
    CHECK(fk_vtk_poly_points(p, 0) == NULL && fk_vtk_poly_status(p) == FK_VTK_EINVAL);
    CHECK(fk_vtk_poly_points(p, SIZE_MAX / 2) == NULL && fk_vtk_poly_status(p) == FK_VTK_EINVAL);
    /* 2^50 points = 27 PB: representable, but no machine can allocate it
     * (the ctest sets ASAN_OPTIONS=allocator_may_return_null=1 so that a
     * sanitizer build reports instead of aborting). */
    CHECK(fk_vtk_poly_points(p, (size_t)1 << 50) == NULL);
    CHECK(fk_vtk_poly_status(p) == FK_VTK_ENOMEM);
    CHECK(strstr(fk_vtk_poly_error(p), "cannot allocate") != NULL);
    CHECK(fk_vtk_poly_npoints(p) == 0);

    x = fk_vtk_poly_points(p, 4);
    CHECK(x != NULL && fk_vtk_poly_status(p) == FK_VTK_OK);
    /* bad names and component counts */
    CHECK(fk_vtk_poly_array_f64(p, NULL, 1) == NULL && fk_vtk_poly_status(p) == FK_VTK_EINVAL);
    CHECK(fk_vtk_poly_array_f64(p, "", 1) == NULL && fk_vtk_poly_status(p) == FK_VTK_EINVAL);
    CHECK(fk_vtk_poly_array_f64(p, "a\"b", 1) == NULL);
    CHECK(fk_vtk_poly_array_f64(p, "a<b", 1) == NULL);
    CHECK(fk_vtk_poly_array_f64(p, "a\nb", 1) == NULL);
    CHECK(fk_vtk_poly_array_f64(p, "a", 0) == NULL && fk_vtk_poly_status(p) == FK_VTK_EINVAL);
    CHECK(fk_vtk_poly_array_f64(p, "a", -3) == NULL);
    f = fk_vtk_poly_array_f32(p, "one", 1);
    CHECK(f != NULL);
    /* changing n once arrays exist is refused, and n stays 4 */
    CHECK(fk_vtk_poly_points(p, 5) == NULL && fk_vtk_poly_status(p) == FK_VTK_EINVAL);
    CHECK(fk_vtk_poly_npoints(p) == 4);
    CHECK(fk_vtk_poly_points_f32(p, 4) != NULL); /* same n: allowed */
    /* active attributes */
    CHECK(fk_vtk_poly_set_normals(p, "nope") == FK_VTK_EINVAL);
    CHECK(strstr(fk_vtk_poly_error(p), "'nope'") != NULL);
    CHECK(fk_vtk_poly_set_normals(p, NULL) == FK_VTK_EINVAL);
    CHECK(fk_vtk_poly_set_normals(p, "one") == FK_VTK_EINVAL); /* 1 component */
    CHECK(fk_vtk_poly_array_u8(p, "u3", 3) != NULL);
    CHECK(fk_vtk_poly_set_normals(p, "u3") == FK_VTK_EINVAL); /* not floating */
    CHECK(fk_vtk_poly_array_f64(p, "five", 5) != NULL);
    CHECK(fk_vtk_poly_set_scalars(p, "five") == FK_VTK_EINVAL);
    CHECK(fk_vtk_poly_set_scalars(p, "one") == FK_VTK_OK);
    /* cells */
    CHECK(fk_vtk_poly_cells(p, (fk_vtk_cell_kind)7, 1, 2, &off, &con) == FK_VTK_EINVAL);
    CHECK(off == NULL && con == NULL);
    CHECK(fk_vtk_poly_cells(p, FK_VTK_LINES, 1, 2, NULL, &con) == FK_VTK_EINVAL);
    CHECK(fk_vtk_poly_cells(p, FK_VTK_LINES, 0, 3, &off, &con) == FK_VTK_EINVAL);
    CHECK(fk_vtk_poly_cells(p, FK_VTK_LINES, 0, 0, &off, &con) == FK_VTK_OK);
    CHECK(off == NULL && con == NULL);
    CHECK(fk_vtk_poly_cells(p, FK_VTK_LINES, SIZE_MAX, 2, &off, &con) == FK_VTK_EINVAL);
    /* write arguments */
    CHECK(fk_vtk_poly_write(p, NULL, FK_VTK_NONE, 0) == FK_VTK_EINVAL);
    CHECK(fk_vtk_poly_write(p, "", FK_VTK_NONE, 0) == FK_VTK_EINVAL);
    CHECK(fk_vtk_poly_write(p, out("lvl.vtp"), FK_VTK_ZLIB, 10) == FK_VTK_EINVAL);
    CHECK(strstr(fk_vtk_poly_error(p), "lvl.vtp") != NULL);
    CHECK(fk_vtk_poly_write(p, out("cmp.vtp"), (fk_vtk_compression)9, 0) == FK_VTK_EINVAL);
    CHECK(!exists(out("lvl.vtp")) && !exists(out("cmp.vtp")));
    fk_vtk_poly_free(p);

    /* status strings: all distinct, unknown values handled */
    {
        int a, b;
        for (a = FK_VTK_OK; a <= FK_VTK_EINTERNAL; a++) {
            CHECK(fk_vtk_status_str((fk_vtk_status)a) != NULL);
            CHECK(strcmp(fk_vtk_status_str((fk_vtk_status)a), "unknown fk_vtk_status") != 0);
            for (b = FK_VTK_OK; b < a; b++)
                CHECK(strcmp(fk_vtk_status_str((fk_vtk_status)a),
                             fk_vtk_status_str((fk_vtk_status)b)) != 0);
        }
        CHECK(strcmp(fk_vtk_status_str((fk_vtk_status)99), "unknown fk_vtk_status") == 0);
    }
    /* compression names round-trip; anything else is EPARSE, *out untouched */
    {
        static const char *names[] = {"none", "zlib", "lz4", "lzma"};
        int j;
        for (j = 0; j < 4; j++) {
            CHECK(fk_vtk_compression_parse(names[j], &c) == FK_VTK_OK);
            CHECK((int)c == j);
            CHECK(strcmp(fk_vtk_compression_name(c), names[j]) == 0);
        }
        c = FK_VTK_LZ4;
        CHECK(fk_vtk_compression_parse("ZLIB", &c) == FK_VTK_EPARSE && c == FK_VTK_LZ4);
        CHECK(fk_vtk_compression_parse("zlib ", &c) == FK_VTK_EPARSE && c == FK_VTK_LZ4);
        CHECK(fk_vtk_compression_parse("", &c) == FK_VTK_EPARSE && c == FK_VTK_LZ4);
        CHECK(fk_vtk_compression_parse(NULL, &c) == FK_VTK_EINVAL);
        CHECK(fk_vtk_compression_parse("lz4", NULL) == FK_VTK_EINVAL);
        CHECK(strcmp(fk_vtk_compression_name((fk_vtk_compression)42), "unknown") == 0);
    }
}

/* Each malformed cell array is refused by fk_vtk_poly_write with EINVAL and
 * a message naming the rule; no file (and no temporary) is created. */
static void test_bad_cells(void)
{
    static const struct {
        int64_t off0, off1, con0, con1;
        const char *what;
    } cases[] = {
        {1, 2, 0, 1, "offsets[0]"},      /* must start at 0           */
        {0, 1, 0, 1, "must equal nconn"}, /* last offset != nconn      */
        {0, 2, 0, 3, "connectivity[1]"},  /* id 3 >= npoints = 3       */
        {0, 2, -1, 1, "connectivity[0]"}, /* negative id               */
    };
    size_t j;
    for (j = 0; j < sizeof cases / sizeof cases[0]; j++) {
        fk_vtk_poly *p = fk_vtk_poly_create();
        double *x = fk_vtk_poly_points(p, 3);
        int64_t *off, *con;
        CHECK(x != NULL);
        if (!x) {
            fk_vtk_poly_free(p);
            continue;
        }
        memset(x, 0, 9 * sizeof *x);
        CHECK(fk_vtk_poly_cells(p, FK_VTK_LINES, 1, 2, &off, &con) == FK_VTK_OK);
        off[0] = cases[j].off0;
        off[1] = cases[j].off1;
        con[0] = cases[j].con0;
        con[1] = cases[j].con1;
        CHECK(fk_vtk_poly_write(p, out("bad_cells.vtp"), FK_VTK_ZLIB, 0) == FK_VTK_EINVAL);
        if (!strstr(fk_vtk_poly_error(p), cases[j].what) || !strstr(fk_vtk_poly_error(p), "lines"))
            fprintf(stderr, "case %u: message '%s' lacks '%s'\n", (unsigned)j,
                    fk_vtk_poly_error(p), cases[j].what);
        CHECK(strstr(fk_vtk_poly_error(p), cases[j].what) != NULL);
        CHECK(strstr(fk_vtk_poly_error(p), "bad_cells.vtp") != NULL);
        CHECK(!exists(out("bad_cells.vtp")));
        fk_vtk_poly_free(p);
    }
    /* decreasing offsets */
    {
        fk_vtk_poly *p = fk_vtk_poly_create();
        double *x = fk_vtk_poly_points(p, 3);
        int64_t *off, *con;
        if (x)
            memset(x, 0, 9 * sizeof *x);
        CHECK(fk_vtk_poly_cells(p, FK_VTK_POLYS, 2, 3, &off, &con) == FK_VTK_OK);
        if (off && con) {
            off[0] = 0;
            off[1] = 4;
            off[2] = 3;
            con[0] = 0;
            con[1] = 1;
            con[2] = 2;
        }
        CHECK(fk_vtk_poly_write(p, out("bad_cells.vtp"), FK_VTK_NONE, 0) == FK_VTK_EINVAL);
        CHECK(strstr(fk_vtk_poly_error(p), "polys: offsets decrease at index 2") != NULL);
        fk_vtk_poly_free(p);
    }
}

/* File-system failures: EIO, the path in the message, no temporary left,
 * and an existing target untouched. */
static void test_io_errors(void)
{
    fk_vtk_poly *p = fill_sample(0);
    const char *isdir = out("isdir.vtp");
    if (!p)
        return;
    /* missing folder: the temporary cannot even be created */
    CHECK(fk_vtk_poly_write(p, out("no_such_dir/x.vtp"), FK_VTK_ZLIB, 0) == FK_VTK_EIO);
    CHECK(strstr(fk_vtk_poly_error(p), "no_such_dir/x.vtp") != NULL);
    CHECK(strstr(fk_vtk_poly_error(p), "No such file") != NULL);
    printf("missing folder -> %s\n", fk_vtk_poly_error(p));
    /* path is a directory: everything is written, then rename() fails; the
     * temporary must be removed and the directory left as it was */
    if (mkdir(isdir, 0777) != 0 && errno != EEXIST)
        CHECK(!"mkdir isdir.vtp");
    CHECK(fk_vtk_poly_write(p, isdir, FK_VTK_LZ4, 0) == FK_VTK_EIO);
    CHECK(strstr(fk_vtk_poly_error(p), "isdir.vtp") != NULL);
    CHECK(strstr(fk_vtk_poly_error(p), "rename") != NULL);
    printf("target is a directory -> %s\n", fk_vtk_poly_error(p));
    {
        struct stat st;
        CHECK(stat(isdir, &st) == 0 && S_ISDIR(st.st_mode));
    }
    CHECK(count_temporaries() == 0);
    /* the poly is still usable after a failure */
    CHECK(fk_vtk_poly_write(p, out("after_failure.vtp"), FK_VTK_NONE, 0) == FK_VTK_OK);
    fk_vtk_poly_free(p);
}

/* The benchmark peer: VTK's tube filter and default writer. */
static void test_peer(void)
{
    enum { N = 50 };
    double xyz[3 * N];
    char err[512];
    char small[8];
    int i;
    for (i = 0; i < N; i++) {
        /* a polyline that turns in every plane (the tube filter needs no
         * particular shape; only distinct consecutive points) */
        xyz[3 * i + 0] = i / 4.0;
        xyz[3 * i + 1] = (double)(i * i) / 64.0;
        xyz[3 * i + 2] = (double)(i * i * i) / 1024.0;
    }
    CHECK(fk_vtk_peer_tube_and_write(xyz, N, 0.1, 6, out("peer_tube.vtp"), out("peer_line.vtp"),
                                     err, sizeof err) == 0);
    if (err[0])
        fprintf(stderr, "peer: %s\n", err);
    CHECK(err[0] == '\0');
    CHECK(exists(out("peer_tube.vtp")) && exists(out("peer_line.vtp")));
    /* NULL paths skip a file */
    CHECK(fk_vtk_peer_tube_and_write(xyz, N, 0.1, 6, NULL, NULL, err, sizeof err) == 0);
    /* bad arguments */
    CHECK(fk_vtk_peer_tube_and_write(xyz, N, 0.1, 2, NULL, NULL, err, sizeof err) != 0);
    CHECK(strstr(err, "sides") != NULL);
    CHECK(fk_vtk_peer_tube_and_write(xyz, N, -1.0, 6, NULL, NULL, err, sizeof err) != 0);
    CHECK(fk_vtk_peer_tube_and_write(xyz, 1, 0.1, 6, NULL, NULL, err, sizeof err) != 0);
    CHECK(fk_vtk_peer_tube_and_write(NULL, N, 0.1, 6, NULL, NULL, NULL, 0) != 0);
    /* truncation keeps the terminating NUL */
    CHECK(fk_vtk_peer_tube_and_write(xyz, N, 0.1, 2, NULL, NULL, small, sizeof small) != 0);
    CHECK(strlen(small) == sizeof small - 1);
    /* a write failure names the path */
    CHECK(fk_vtk_peer_tube_and_write(xyz, N, 0.1, 6, out("no_such_dir/t.vtp"), NULL, err,
                                     sizeof err) != 0);
    CHECK(strstr(err, "no_such_dir/t.vtp") != NULL);
    printf("peer failure -> %s\n", err);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: %s OUTDIR\n", argv[0]);
        return 1;
    }
    if (strlen(argv[1]) >= sizeof outdir) {
        fprintf(stderr, "%s: OUTDIR too long\n", argv[0]);
        return 1;
    }
    strcpy(outdir, argv[1]);
    if (mkdir(outdir, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "%s: cannot create %s: %s\n", argv[0], outdir, strerror(errno));
        return 1;
    }
    write_samples();
    test_overwrite();
    test_argument_errors();
    test_bad_cells();
    test_io_errors();
    test_peer();
    CHECK(count_temporaries() == 0);
    return fk_check_failures();
}
