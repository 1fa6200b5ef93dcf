/* frenetkit/types.h -- the small value types shared by every module.
 *
 *   fk_vec3  a vector of R^3                      {x, y, z}
 *   fk_mat3  a 3x3 matrix, row-major: m[row][col]
 *   fk_quat  a quaternion a + b i + c j + d k     {a, b, c, d}, scalar FIRST
 *            (the chapter's (23.15); never x, y, z, w)
 *
 * All are plain structs of doubles with no padding, so an array of n fk_vec3
 * is also an array of 3n doubles (this is relied on when arrays are handed to
 * VTK) and they are passed by value.
 */
#ifndef FRENETKIT_TYPES_H
#define FRENETKIT_TYPES_H

/* pi to 21 digits: M_PI is POSIX, not C11. */
#define FK_PI 3.14159265358979323846264

typedef struct fk_vec3 { double x, y, z; } fk_vec3;
typedef struct fk_mat3 { double m[3][3]; } fk_mat3;
typedef struct fk_quat { double a, b, c, d; } fk_quat;

#endif
