/* Floor contact (the paper's 3.6) for one state: the stages of stage_forces.h. */
#include "internal.h"
#include "stages1.h"

double tni_lowest_point(const tn_model *m, const tn_state *s)
{
    double low = HUGE_VAL, centre[3], axis[3][3], p[3];
    int g, k;
    for (g = 0; g < m->ngeom; g++)
        if (m->geom_type[g] == TN_GEOM_BOX) {
            double z = tw_box_lowest(m, s, g, centre, axis);
            if (z < low)
                low = z;
        } else
            for (k = 0; k < m->geom_point_num[g]; k++) {
                tw_round_point(m, s, g, k, p);
                if (p[2] < low)
                    low = p[2];
            }
    return low;
}

int tn_contact_forces(const tn_model *m, tn_state *s)
{
    return tw_contact(m, s, TW_CONTACT_APPLY);
}

void tni_contact_commit(const tn_model *m, tn_state *s)
{
    tw_contact_commit(m, s);
}
