/* Prints the bounding box of each mesh file named on the command line, as tentou reads it
 * (tni_mesh_bounds, no scale or placement): "file lo_x lo_y lo_z hi_x hi_y hi_z", for
 * test/collada_assimp.sh to compare with another reader. Exits 1 at the first refused file. */
#include <stdio.h>

#include "tentou.h"
#include "io/mesh.h"

int main(int argc, char **argv)
{
    static const double one[3] = {1, 1, 1}, R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, t[3] = {0};
    int i;
    for (i = 1; i < argc; i++) {
        double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
        tn_error err;
        char msg[600];
        if (tni_mesh_bounds(argv[i], one, R, t, lo, hi, &err) != TN_OK) {
            tn_error_format(&err, msg, sizeof msg);
            fprintf(stderr, "%s\n", msg);
            return 1;
        }
        printf("%s %.17g %.17g %.17g %.17g %.17g %.17g\n", argv[i], lo[0], lo[1], lo[2], hi[0],
               hi[1], hi[2]);
    }
    return 0;
}
