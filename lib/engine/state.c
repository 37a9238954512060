/* State allocation and reset; inputs. */
#include "tentou/dynamics.h"

#include <stdlib.h>
#include <string.h>

tn_state *tn_state_new(const tn_model *m)
{
    tn_state *s = calloc(1, sizeof *s);
    if (s)
        tn_state_reset(m, s);
    return s;
}

void tn_state_free(tn_state *s)
{
    free(s);
}

void tn_state_reset(const tn_model *m, tn_state *s)
{
    memset(s, 0, sizeof *s);
    tn_model_start_q(m, s->q);
    tn_kinematics(m, s);
}

void tn_input_clear(tn_input *in)
{
    memset(in, 0, sizeof *in);
}
