/* The surface of a round contact geometry -- a sphere, or a capsule (a cylinder capped by two
 * half spheres) -- as a grid of world points with their outward normals, for draw.c to shade
 * and to cast as a shadow. The grid runs in rings from the lower pole to the upper one: the
 * lower half sphere about the segment's lower end, then the upper about its upper end, so the
 * band between the two equators is the cylinder (a sphere's is flat and draws nothing). */
#include "viewer.h"

#include <math.h>

#define PI 3.14159265358979323846

int tnv_round_grid(const tn_scene_box *b, double p[TNV_ROUND_RINGS][TNV_ROUND_SLICES + 1][3],
                   double n[TNV_ROUND_RINGS][TNV_ROUND_SLICES + 1][3])
{
    double r = 0.5 * b->size[0];
    double half = b->type == TN_GEOM_CAPSULE ? 0.5 * (b->size[2] - b->size[0]) : 0.0;
    int i, j, a;
    if (b->type != TN_GEOM_SPHERE && b->type != TN_GEOM_CAPSULE)
        return -1;
    for (i = 0; i < TNV_ROUND_RINGS; i++) {
        /* rings 0 .. CAP at latitudes -90 .. 0 degrees about the lower end, then CAP+1 ..
         * 2 CAP+1 at 0 .. 90 about the upper end */
        int upper = i > TNV_ROUND_CAP;
        int step = upper ? i - TNV_ROUND_CAP - 1 : i;
        double lat = (upper ? 0.0 : -0.5 * PI) + 0.5 * PI * step / TNV_ROUND_CAP;
        double zc = upper ? half : -half;
        for (j = 0; j <= TNV_ROUND_SLICES; j++) {
            double lon = 2 * PI * (j % TNV_ROUND_SLICES) / TNV_ROUND_SLICES, local[3];
            local[0] = cos(lat) * cos(lon);
            local[1] = cos(lat) * sin(lon);
            local[2] = sin(lat);
            /* the normal is the unit direction from the nearest segment point; both turn
             * into world by the geometry's axes (rot, row-major, geometry to world) */
            for (a = 0; a < 3; a++) {
                n[i][j][a] = b->rot[3 * a] * local[0] + b->rot[3 * a + 1] * local[1] +
                             b->rot[3 * a + 2] * local[2];
                p[i][j][a] = b->center[a] + r * n[i][j][a] + zc * b->rot[3 * a + 2];
            }
        }
    }
    return 0;
}
