/* Fall and injury labels (see tentou/labels.h for every label's source). */
#include "tentou/labels.h"
#include "engine/spatial.h"

void tn_label_links_find(const tn_model *m, tn_label_links *ll)
{
    ll->hip[0] = tn_model_link_index(m, "pelvis");
    ll->hip[1] = tn_model_link_index(m, "r_thigh");
    ll->hip[2] = tn_model_link_index(m, "l_thigh");
    ll->wrist[0] = tn_model_link_index(m, "r_hand");
    ll->wrist[1] = tn_model_link_index(m, "l_hand");
}

double tn_hic_ais3(double hic)
{
    if (!(hic > 0.0))
        return 0.0;
    return 1.0 / (1.0 + exp(3.39 + 200.0 / hic - 0.00372 * hic));
}

const char *tn_fall_direction_name(tn_fall_direction d)
{
    static const char *const names[] = {"none", "forward", "left", "backward", "right"};
    return d >= TN_FALL_NONE && d <= TN_FALL_RIGHT ? names[d] : "none";
}

/* the largest peak force over links, and the link */
static double peak_of(const tn_damage *d, const int *links, int n, int *at)
{
    double top = 0.0;
    int i;
    *at = -1;
    for (i = 0; i < n; i++)
        if (links[i] >= 0 && (*at < 0 || d->link_peak_force[links[i]] > top)) {
            top = d->link_peak_force[links[i]];
            *at = links[i];
        }
    return top;
}

void tn_labels_compute(tn_labels *lab, const tn_model *m, const tn_damage *d,
                       const tn_label_links *ll, const double com_start[3],
                       const double com_end[3])
{
    double dx = com_end[0] - com_start[0], dy = com_end[1] - com_start[1], az;
    int l;
    memset(lab, 0, sizeof *lab);
    lab->first_link = -1;
    lab->first_time = -1.0;
    for (l = 0; l < m->nlink; l++) {
        double t = d->link_first_impact[l];
        if (t > 0.0 && (lab->first_link < 0 || t < lab->first_time)) {
            lab->first_link = l;
            lab->first_time = t;
            lab->first_speed = d->link_impact_speed[l];
        }
    }
    lab->com_travel = sqrt(dx * dx + dy * dy);
    az = atan2(dy, dx) * 180.0 / TNI_PI;
    if (az < 0.0)
        az += 360.0;
    if (az >= 360.0) /* a tiny negative angle rounds up to 360 */
        az -= 360.0;
    lab->direction_deg = az;
    if (lab->com_travel < 0.05)
        lab->direction = TN_FALL_NONE;
    else if (az < 45.0 || az >= 315.0)
        lab->direction = TN_FALL_FORWARD;
    else if (az < 135.0)
        lab->direction = TN_FALL_LEFT;
    else if (az < 225.0)
        lab->direction = TN_FALL_BACKWARD;
    else
        lab->direction = TN_FALL_RIGHT;
    lab->hic15 = d->head_link >= 0 ? d->hic15 : 0.0;
    lab->p_ais3 = tn_hic_ais3(lab->hic15);
    lab->head_touched = d->head_link >= 0 && d->link_first_impact[d->head_link] >= 0.0;
    lab->hip_force = peak_of(d, ll->hip, 3, &lab->hip_link);
    lab->hip_ratio = lab->hip_force / TN_FEMUR_FRACTURE_FORCE;
    lab->wrist_force = peak_of(d, ll->wrist, 2, &lab->wrist_link);
    lab->wrist_ratio = lab->wrist_force / TN_RADIUS_FRACTURE_FORCE;
}
