/* Floor contact (the paper's 3.6) for one state: the stages of stage_forces.h. */
#include "internal.h"
#include "stages1.h"

double tni_lowest_corner(const tn_model *m, const tn_state *s)
{
    double low = HUGE_VAL, centre[3], axis[3][3];
    int l;
    for (l = 0; l < m->nlink; l++)
        if (m->link_box_size[l][0] > 0) {
            double z = tw_box_in_world(m, s, l, centre, axis);
            if (z < low)
                low = z;
        }
    return low;
}

int tn_contact_forces(const tn_model *m, tn_state *s)
{
    return tw_contact(m, s, 1);
}

void tni_contact_commit(const tn_model *m, tn_state *s)
{
    tw_contact_commit(m, s);
}
