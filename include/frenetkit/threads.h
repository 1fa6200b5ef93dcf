/* frenetkit/threads.h -- how many threads the frames' sweeps use
 * (frames.h: fk_frames_compute and fk_frames_from_samples split their
 * samples into that many chunks, at least 20000 samples each). The core
 * reads no environment and asks the system nothing: the program says (the
 * command line takes FRENETKIT_THREADS, else the online processors).
 *
 * Index
 *   #define FK_THREADS_MAX 64
 *   void fk_threads_set(int n);
 *   int  fk_threads(void);
 *
 * The setting is process-wide: set it before computing, not while another
 * thread computes frames. The results never depend on it (the chunks start
 * at multiples of 64 samples and are joined afterwards), only the time. */
#ifndef FRENETKIT_THREADS_H
#define FRENETKIT_THREADS_H

#ifdef __cplusplus
extern "C" {
#endif

#define FK_THREADS_MAX 64

/* n clamped to [1, FK_THREADS_MAX]. The default is 1. */
void fk_threads_set(int n);

/* The current setting, in [1, FK_THREADS_MAX]. */
int fk_threads(void);

#ifdef __cplusplus
}
#endif

#endif
