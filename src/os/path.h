/* path.h - file names as the operating system spells them.  POSIX has one
 * separator, '/'; Windows takes '/' and '\' alike and an absolute name may
 * start with a drive ("C:\course", "Z:/tmp") or "\\server\share".  The
 * core splits and joins names only through these, so a tour opened as
 * C:\course\tours\lecture10.ini finds its scenes beside it.  Bytes are
 * passed through: a UTF-8 user folder is just more bytes between them. */
#ifndef SHADING_OS_PATH_H
#define SHADING_OS_PATH_H

#include <stdbool.h>
#include <stddef.h>

/* The separator a joined name gets: what the system itself prints. */
#if defined(_WIN32)
#define SL_PATH_SEP '\\'
#else
#define SL_PATH_SEP '/'
#endif

/* True for a separator: '/', and on Windows '\' too. */
bool sl_path_is_sep(char c);

/* The last separator in p, or NULL when p has none. */
const char *sl_path_last_sep(const char *p);

/* True when p names a file without the working directory's help: "/x",
 * and on Windows "\x", "C:\x", "C:/x" and "\\server\share". */
bool sl_path_is_absolute(const char *p);

/* True when p has a separator (or, on Windows, a drive "C:"): a name that
 * says where it is rather than a bare word. */
bool sl_path_has_dir(const char *p);

/* The directory part of p into dir (dirlen bytes): "." when p has none,
 * the root ("/", "C:\") for a name directly in it.  Returns p's last part. */
const char *sl_path_split(const char *p, char *dir, size_t dirlen);

#endif
