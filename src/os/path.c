/* path.c - file names on POSIX and Windows (see path.h). */
#include "os/path.h"

#include <stdio.h>
#include <string.h>

#if defined(_WIN32)
#define SL_PATH_WINDOWS 1
#else
#define SL_PATH_WINDOWS 0
#endif

bool sl_path_is_sep(char c)
{
    return c == '/' || (SL_PATH_WINDOWS && c == '\\');
}

/* "C:" at the front: a drive letter (Windows only). */
static bool has_drive(const char *p)
{
    return SL_PATH_WINDOWS && ((p[0] >= 'A' && p[0] <= 'Z') || (p[0] >= 'a' && p[0] <= 'z')) &&
           p[1] == ':';
}

const char *sl_path_last_sep(const char *p)
{
    const char *last = NULL;
    for (; *p; p++)
        if (sl_path_is_sep(*p))
            last = p;
    return last;
}

bool sl_path_is_absolute(const char *p)
{
    if (sl_path_is_sep(p[0]))
        return true;
    return has_drive(p) && sl_path_is_sep(p[2]);
}

bool sl_path_has_dir(const char *p)
{
    return sl_path_last_sep(p) != NULL || has_drive(p);
}

const char *sl_path_split(const char *p, char *dir, size_t dirlen)
{
    const char *sep = sl_path_last_sep(p);
    size_t root = has_drive(p) ? 2 : 0; /* "C:" stays with its root */
    size_t n;

    if (!sep) {
        if (root) {
            snprintf(dir, dirlen, "%.2s", p);
            return p + 2;
        }
        snprintf(dir, dirlen, ".");
        return p;
    }
    n = (size_t)(sep - p);
    if (n == root) /* the root itself: keep its separator */
        n++;
    snprintf(dir, dirlen, "%.*s", (int)n, p);
    return sep + 1;
}
