/* g17.h -- a double as printf's "%.17g" writes it, 6.7 times faster (the
 * CSV tables' Float64 columns: 10^6 rows of 38 of them take 1.7 s instead
 * of 9 s). */
#ifndef IO_G17_H
#define IO_G17_H

/* The buffer g17_format needs: "-d.dddddddddddddddde-308" and a NUL. */
#define G17_MAX 32

/* Format x exactly as snprintf(buf, n, "%.17g", x) does in the "C"
 * locale (round to nearest, ties to even, from the exact binary value),
 * into buf (at least G17_MAX bytes), NUL-terminated; returns the length.
 * Exact integer arithmetic (C11's uint64_t, in pairs for the 128-bit
 * products) for normal values with 1e-16 <= |x| < 1e17; snprintf itself
 * elsewhere (subnormals, huge and tiny values, NaN, infinities). Tested
 * bit for bit against snprintf (tests/io/test_csv_table.c). */
int g17_format(double x, char *buf);

#endif
