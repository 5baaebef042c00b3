/*
 * keys.h - key sequences as --keys writes them, and back (no GL).
 */
#ifndef SHADING_KEYS_H
#define SHADING_KEYS_H

#include <stddef.h>

/* --keys: parses a key sequence into codes.  Printable characters stand
 * for themselves; <left> <right> <up> <down> <esc> <space> <lt> (for '<')
 * <gt> and <s-left> ... name the others.  Returns the count, or -1 with a
 * reason naming the bad token. */
int sl_keys_parse(const char *seq, int *keys, int max_keys, char *err, size_t errlen);
/* The names <...> that sl_keys_parse takes, space-separated, for --help
 * and its own message. */
const char *sl_keys_named_list(void);
/* The --keys spelling of a key code ("a", "<left>", "<lt>"), written into
 * buf (16 bytes hold any); NULL for a code that has none.  The window's
 * --trace names each key so that a test can replay what the mouse sent. */
const char *sl_keys_name(int key, char *buf, size_t size);

#endif
