/* Writing a keyframe file (schema: docs/scenario-format.md; tn_keyframe_load reads it back). */
#include "tentou/scenario.h"
#include "engine/spatial.h"

tn_status tn_keyframe_write(const tn_control *c, const tn_model *m, const char *path,
                            const char *comment, tn_error *err)
{
    tn_atomic_file out;
    tn_status st;
    int j;
    if ((st = tn_atomic_open(&out, path, err)))
        return st;
    fprintf(out.fp, "# tentou keyframe: reflex stiffness kp (N m/rad) and target angle (degrees) "
                    "per DOF (N/m and m for a prismatic DOF)\n");
    if (comment && comment[0])
        fprintf(out.fp, "# %s\n", comment);
    fprintf(out.fp, "keyframe:\n");
    for (j = 0; j < m->ndof; j++)
        fprintf(out.fp, "  %s: {kp: %.17g, target: %.17g}\n", m->dof_name[j], c->kp[j],
                c->target[j] / tn_model_dof_unit(m, j));
    return tn_atomic_commit(&out, err);
}
