/* fault.c - failures on cue (see fault.h). */
#include "os/fault.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

bool sl_os_fault(const char *step)
{
    const char *want = getenv("SHADING_OS_FAIL");
    if (!want || strcmp(want, step) != 0)
        return false;
    errno = EIO;
    return true;
}
