/* tentou version (also `tentou --version`) */
#include "mpi.h"
#include "opts.h"
#include "tools.h"

#include <stdio.h>

static const char usage[] = "usage: tentou version   (or: tentou --version)\n"
                            "  Prints the version of tentou.\n";

int tnt_cmd_version(int argc, char **argv)
{
    const tnt_opt opts[] = {{NULL, 0, TNT_OPT_FLAG, NULL, 0, 0, NULL}};
    const char *pos[1];
    int npos, rc = tnt_opts_parse("tentou version", usage, opts, argc, argv, pos, 0, &npos);
    if (rc != TNT_OPTS_OK)
        return rc == TNT_OPTS_HELP ? 0 : 2;
    printf("tentou %s\n", TN_VERSION_STRING);
    if (tnt_mpi_name())
        printf("built with MPI: %s\n", tnt_mpi_name());
    return 0;
}
