/* gen_helix_sample.c -- a small file set for check_outputs.py, written with
 * the VTK adapter from closed forms (no frenetkit core involved).
 *
 * usage: gen_helix_sample DIR NAME [none|zlib|lz4|lzma [DEFECT]]
 *   writes DIR/NAME.vtp (the sampled curve with its frame arrays) and
 *   DIR/NAME_tube.vtp (a tube swept with that frame), compressed as asked
 *   (default zlib). Exit status 0 on success, 1 with a message on stderr.
 *   DEFECT plants one error for the tests that check_outputs.py notices it:
 *     flip_q   the quaternion of sample NSAMP/2 is negated (same rotation,
 *              but the lift is no longer sign-continuous);
 *     tilt_N   N of sample NSAMP/2 gets 1e-9 added to its x component
 *              (F is then non-orthonormal by ~1e-9 >> 1e-12).
 *
 * The curve is the circular helix r(t) = (a cos t, a sin t, c t), with
 * w = sqrt(a^2 + c^2):
 *   T = (-a sin t, a cos t, c) / w      N = (-cos t, -sin t, 0)
 *   B = (c sin t, -c cos t, a) / w      curvature a / w^2, torsion c / w^2
 *   speed w, arclength w t (t from 0), speed_rate 0, and every error 0.
 * The quaternion q = (a, b, c, d), scalar first, is taken from the matrix
 * F = [T N B] (columns) by Shepperd's method, normalised, and its sign is
 * chosen so consecutive quaternions have a non-negative dot product; the
 * rotation vector is its logarithm (axis times angle, |angle| <= pi). The
 * closed-form errors are exactly 0 and no sample is degenerate.
 */
#include "frenetkit/vtk/poly_write.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

enum { NSAMP = 400, SIDES = 12 };
static const double HA = 2.0, HC = 0.5; /* helix radius and pitch / 2 pi */
static const double TUBE_R = 0.3;
static const double PI = 3.14159265358979323846;

static void quat_from_frame(double F[3][3], double q[4]) /* F not modified */
{
    double tr = F[0][0] + F[1][1] + F[2][2], s, n;
    if (tr > 0) {
        s = 2 * sqrt(1 + tr);
        q[0] = s / 4;
        q[1] = (F[2][1] - F[1][2]) / s;
        q[2] = (F[0][2] - F[2][0]) / s;
        q[3] = (F[1][0] - F[0][1]) / s;
    } else if (F[0][0] >= F[1][1] && F[0][0] >= F[2][2]) {
        s = 2 * sqrt(1 + F[0][0] - F[1][1] - F[2][2]);
        q[0] = (F[2][1] - F[1][2]) / s;
        q[1] = s / 4;
        q[2] = (F[0][1] + F[1][0]) / s;
        q[3] = (F[0][2] + F[2][0]) / s;
    } else if (F[1][1] >= F[2][2]) {
        s = 2 * sqrt(1 + F[1][1] - F[0][0] - F[2][2]);
        q[0] = (F[0][2] - F[2][0]) / s;
        q[1] = (F[0][1] + F[1][0]) / s;
        q[2] = s / 4;
        q[3] = (F[1][2] + F[2][1]) / s;
    } else {
        s = 2 * sqrt(1 + F[2][2] - F[0][0] - F[1][1]);
        q[0] = (F[1][0] - F[0][1]) / s;
        q[1] = (F[0][2] + F[2][0]) / s;
        q[2] = (F[1][2] + F[2][1]) / s;
        q[3] = s / 4;
    }
    n = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    q[0] /= n;
    q[1] /= n;
    q[2] /= n;
    q[3] /= n;
}

/* log of the unit quaternion q: the rotation vector angle * axis. */
static void rotvec_from_quat(const double q[4], double rv[3])
{
    double sgn = q[0] < 0 ? -1.0 : 1.0; /* q and -q are the same rotation */
    double v = sqrt(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    double f = v > 0 ? 2 * atan2(v, fabs(q[0])) / v : 2.0; /* angle / |v| */
    rv[0] = sgn * f * q[1];
    rv[1] = sgn * f * q[2];
    rv[2] = sgn * f * q[3];
}

static int fail(const fk_vtk_poly *p, const char *what)
{
    fprintf(stderr, "gen_helix_sample: %s: %s\n", what, p ? fk_vtk_poly_error(p) : "NULL poly");
    return 1;
}

int main(int argc, char **argv)
{
    char path[4096];
    fk_vtk_compression comp = FK_VTK_ZLIB;
    const double w = sqrt(HA * HA + HC * HC);
    fk_vtk_poly *line, *tube;
    double *x, *t, *T, *N, *B, *kap, *tau, *kerr, *terr, *speed, *arc, *sr, *te, *fe, *q, *rv, *dv, *rn, *rb, *tw, *hs, *cv;
    unsigned char *deg, *unv, *infl;
    double *tx, *tn, *tt, *tk, *tq, *tke, *tte, *tsp, *tarc;
    int64_t *off, *con;
    int i, j, status = 0, defect = 0;

    if (argc < 3 || argc > 5) {
        fprintf(stderr, "usage: gen_helix_sample DIR NAME [none|zlib|lz4|lzma [flip_q|tilt_N]]\n");
        return 1;
    }
    if (argc >= 4 && fk_vtk_compression_parse(argv[3], &comp) != FK_VTK_OK) {
        fprintf(stderr, "gen_helix_sample: unknown compression '%s'\n", argv[3]);
        return 1;
    }
    if (argc == 5) {
        if (strcmp(argv[4], "flip_q") == 0)
            defect = 1;
        else if (strcmp(argv[4], "tilt_N") == 0)
            defect = 2;
        else {
            fprintf(stderr, "gen_helix_sample: unknown defect '%s'\n", argv[4]);
            return 1;
        }
    }

    line = fk_vtk_poly_create();
    if (!line || !(x = fk_vtk_poly_points(line, NSAMP)))
        return fail(line, "points");
    t = fk_vtk_poly_array_f64(line, "t", 1);
    T = fk_vtk_poly_array_f64(line, "T", 3);
    N = fk_vtk_poly_array_f64(line, "N", 3);
    B = fk_vtk_poly_array_f64(line, "B", 3);
    kap = fk_vtk_poly_array_f64(line, "curvature", 1);
    tau = fk_vtk_poly_array_f64(line, "torsion", 1);
    kerr = fk_vtk_poly_array_f64(line, "curvature_error", 1);
    terr = fk_vtk_poly_array_f64(line, "torsion_error", 1);
    speed = fk_vtk_poly_array_f64(line, "speed", 1);
    arc = fk_vtk_poly_array_f64(line, "arclength", 1);
    sr = fk_vtk_poly_array_f64(line, "speed_rate", 1);
    te = fk_vtk_poly_array_f64(line, "tangent_error", 1);
    fe = fk_vtk_poly_array_f64(line, "frame_error", 1);
    q = fk_vtk_poly_array_f64(line, "quaternion", 4);
    rv = fk_vtk_poly_array_f64(line, "rotation_vector", 3);
    dv = fk_vtk_poly_array_f64(line, "darboux", 3);
    hs = fk_vtk_poly_array_f64(line, "half_span", 1);
    cv = fk_vtk_poly_array_f64(line, "curvature_vector", 3);
    rn = fk_vtk_poly_array_f64(line, "rmf_normal", 3);
    rb = fk_vtk_poly_array_f64(line, "rmf_binormal", 3);
    tw = fk_vtk_poly_array_f64(line, "twist", 1);
    infl = fk_vtk_poly_array_u8(line, "inflection", 1);
    deg = fk_vtk_poly_array_u8(line, "degenerate", 1);
    unv = fk_vtk_poly_array_u8(line, "unverified", 1);
    if (!(t && T && N && B && kap && tau && kerr && terr && speed && arc && sr && te && fe && q && rv && dv && hs && cv && rn &&
          rb && tw && infl && deg && unv))
        return fail(line, "arrays");
    for (i = 0; i < NSAMP; i++) {
        double ti = 4 * PI * i / (NSAMP - 1), s = sin(ti), c = cos(ti), F[3][3];
        x[3 * i + 0] = HA * c;
        x[3 * i + 1] = HA * s;
        x[3 * i + 2] = HC * ti;
        t[i] = ti;
        T[3 * i + 0] = -HA * s / w;
        T[3 * i + 1] = HA * c / w;
        T[3 * i + 2] = HC / w;
        N[3 * i + 0] = -c;
        N[3 * i + 1] = -s;
        N[3 * i + 2] = 0;
        B[3 * i + 0] = HC * s / w;
        B[3 * i + 1] = -HC * c / w;
        B[3 * i + 2] = HA / w;
        kap[i] = HA / (w * w);
        tau[i] = HC / (w * w);
        kerr[i] = terr[i] = 0;
        for (j = 0; j < 3; j++) /* the Darboux vector tau T + kappa B */
            dv[3 * i + j] = tau[i] * T[3 * i + j] + kap[i] * B[3 * i + j];
        /* The RMF from N at t = 0: the angle from it to N grows as tau s, so
         * r = cos(tau s) N - sin(tau s) B and T x r = cos(tau s) B + sin(tau s) N. */
        tw[i] = tau[i] * w * ti;
        for (j = 0; j < 3; j++) {
            rn[3 * i + j] = cos(tw[i]) * N[3 * i + j] - sin(tw[i]) * B[3 * i + j];
            rb[3 * i + j] = cos(tw[i]) * B[3 * i + j] + sin(tw[i]) * N[3 * i + j];
        }
        infl[i] = 0;
        speed[i] = w;
        hs[i] = 0; /* closed forms: no step */
        for (j = 0; j < 3; j++) cv[3 * i + j] = kap[i] * N[3 * i + j];
        arc[i] = w * ti;
        sr[i] = te[i] = fe[i] = 0;
        deg[i] = 0;
        unv[i] = 0;
        for (j = 0; j < 3; j++) {
            F[j][0] = T[3 * i + j];
            F[j][1] = N[3 * i + j];
            F[j][2] = B[3 * i + j];
        }
        quat_from_frame(F, q + 4 * i);
        if (i > 0) { /* sign-continuous lift */
            double dot = 0;
            for (j = 0; j < 4; j++)
                dot += q[4 * i + j] * q[4 * (i - 1) + j];
            if (dot < 0)
                for (j = 0; j < 4; j++)
                    q[4 * i + j] = -q[4 * i + j];
        }
        rotvec_from_quat(q + 4 * i, rv + 3 * i);
    }
    if (defect == 1)
        for (j = 0; j < 4; j++)
            q[4 * (NSAMP / 2) + j] = -q[4 * (NSAMP / 2) + j];
    if (defect == 2)
        N[3 * (NSAMP / 2)] += 1e-9;
    if (fk_vtk_poly_set_normals(line, "N") || fk_vtk_poly_set_scalars(line, "curvature"))
        return fail(line, "attributes");
    if (fk_vtk_poly_cells(line, FK_VTK_LINES, 1, NSAMP, &off, &con))
        return fail(line, "cells");
    off[0] = 0;
    off[1] = NSAMP;
    for (i = 0; i < NSAMP; i++)
        con[i] = i;
    snprintf(path, sizeof path, "%s/%s.vtp", argv[1], argv[2]);
    if (fk_vtk_poly_write(line, path, comp, 0) != FK_VTK_OK)
        return fail(line, "write");

    /* The tube: ring i is centred on x_i, spanned by N_i and B_i; point
     * (i, j) = x_i + R (cos phi_j N_i + sin phi_j B_i), its normal the unit
     * vector in brackets. One triangle strip per side j, zig-zagging between
     * rings' points j and j+1. */
    tube = fk_vtk_poly_create();
    if (!tube || !(tx = fk_vtk_poly_points(tube, (size_t)NSAMP * SIDES)))
        return fail(tube, "tube points");
    tn = fk_vtk_poly_array_f64(tube, "Normals", 3);
    tt = fk_vtk_poly_array_f64(tube, "t", 1);
    tk = fk_vtk_poly_array_f64(tube, "curvature", 1);
    tq = fk_vtk_poly_array_f64(tube, "torsion", 1);
    tke = fk_vtk_poly_array_f64(tube, "curvature_error", 1);
    tte = fk_vtk_poly_array_f64(tube, "torsion_error", 1);
    tsp = fk_vtk_poly_array_f64(tube, "speed", 1);
    tarc = fk_vtk_poly_array_f64(tube, "arclength", 1);
    if (!(tn && tt && tk && tq && tke && tte && tsp && tarc))
        return fail(tube, "tube arrays");
    for (i = 0; i < NSAMP; i++)
        for (j = 0; j < SIDES; j++) {
            double phi = 2 * PI * j / SIDES, cp = cos(phi), sp = sin(phi);
            size_t k = (size_t)i * SIDES + (size_t)j, m;
            for (m = 0; m < 3; m++) {
                double nm = cp * N[3 * i + m] + sp * B[3 * i + m];
                tn[3 * k + m] = nm;
                tx[3 * k + m] = x[3 * i + m] + TUBE_R * nm;
            }
            tt[k] = t[i];
            tk[k] = kap[i];
            tq[k] = tau[i];
            tke[k] = kerr[i];
            tte[k] = terr[i];
            tsp[k] = speed[i];
            tarc[k] = arc[i];
        }
    if (fk_vtk_poly_set_normals(tube, "Normals") || fk_vtk_poly_set_scalars(tube, "curvature"))
        return fail(tube, "tube attributes");
    if (fk_vtk_poly_cells(tube, FK_VTK_STRIPS, SIDES, (size_t)SIDES * 2 * NSAMP, &off, &con))
        return fail(tube, "tube cells");
    for (j = 0; j <= SIDES; j++)
        off[j] = (int64_t)j * 2 * NSAMP;
    for (j = 0; j < SIDES; j++)
        for (i = 0; i < NSAMP; i++) {
            con[(size_t)j * 2 * NSAMP + 2 * (size_t)i + 0] = (int64_t)i * SIDES + j;
            con[(size_t)j * 2 * NSAMP + 2 * (size_t)i + 1] = (int64_t)i * SIDES + (j + 1) % SIDES;
        }
    snprintf(path, sizeof path, "%s/%s_tube.vtp", argv[1], argv[2]);
    if (fk_vtk_poly_write(tube, path, comp, 0) != FK_VTK_OK)
        status = fail(tube, "tube write");
    fk_vtk_poly_free(line);
    fk_vtk_poly_free(tube);
    return status;
}
