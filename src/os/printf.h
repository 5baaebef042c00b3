/* printf.h - the format attribute of the lab's printf-like functions.
 * mingw's gcc reads plain "printf" as msvcrt's dialect, which knows no
 * %zu; the build uses mingw's C99 printf (__USE_MINGW_ANSI_STDIO), whose
 * dialect _mingw.h names __MINGW_PRINTF_FORMAT (gnu_printf).  core/math/parse.h
 * passes SL_PRINTF on. */
#ifndef SHADING_OS_PRINTF_H
#define SHADING_OS_PRINTF_H

#include <stdio.h> /* _mingw.h, where mingw defines __MINGW_PRINTF_FORMAT */

#if defined(__MINGW_PRINTF_FORMAT)
#define SL_PRINTF(fmt, args) __attribute__((format(__MINGW_PRINTF_FORMAT, fmt, args)))
#elif defined(__GNUC__)
#define SL_PRINTF(fmt, args) __attribute__((format(printf, fmt, args)))
#else
#define SL_PRINTF(fmt, args)
#endif

#endif
