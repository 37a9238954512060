/* tentou version */
#include "tools.h"

#include <stdio.h>

int tnt_cmd_version(int argc, char **argv)
{
    (void)argc;
    (void)argv;
    printf("tentou %s\n", TN_VERSION_STRING);
    return 0;
}
