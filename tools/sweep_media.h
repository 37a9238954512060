/* The filmstrips and videos of a sweep's falls (sweep_media.c). */
#ifndef TENTOU_SWEEP_MEDIA_H
#define TENTOU_SWEEP_MEDIA_H

#include <signal.h>

#include "tentou.h"

/* Draws every fall's filmstrip and video that st asks for and dir lacks yet, stopping early
 * when *stop is set. 0 when done, 130 when stopped, 1 after an error (printed). */
int tnt_sweep_media(const tn_study *st, const char *dir, const volatile sig_atomic_t *stop);

#endif
