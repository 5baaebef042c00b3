/* fault.h - failures on cue for the writer's tests: SHADING_OS_FAIL names
 * one step of writing a file (open, write, fsync, rename) that file.h's
 * calls then fail with EIO (see file.h). */
#ifndef SHADING_OS_FAULT_H
#define SHADING_OS_FAULT_H

#include <stdbool.h>

/* True, with errno set to EIO, when SHADING_OS_FAIL names step. */
bool sl_os_fault(const char *step);

#endif
