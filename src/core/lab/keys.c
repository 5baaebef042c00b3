/* keys.c - the --keys sequence parser (see lab.h). */
#include <stdio.h>
#include <string.h>

#include "core/lab/lab.h"
#include "core/lab/keys.h"

static const struct {
    const char *name;
    int key;
} named[] = {
    {"left", SL_KEY_LEFT}, {"right", SL_KEY_RIGHT}, {"up", SL_KEY_UP},
    {"down", SL_KEY_DOWN}, {"esc", SL_KEY_ESC},     {"space", ' '},
    {"lt", '<'},           {"gt", '>'},
    {"s-left", SL_KEY_SHIFT_LEFT}, {"s-right", SL_KEY_SHIFT_RIGHT},
    {"s-up", SL_KEY_SHIFT_UP},     {"s-down", SL_KEY_SHIFT_DOWN},
    {"pgdn", SL_KEY_PAGE_DOWN},    {"pgup", SL_KEY_PAGE_UP},
    {"c-left", SL_KEY_CTRL_LEFT},  {"c-right", SL_KEY_CTRL_RIGHT},
    {"c-up", SL_KEY_CTRL_UP},      {"c-down", SL_KEY_CTRL_DOWN},
    {"tab", SL_KEY_TAB},           {"s-tab", SL_KEY_SHIFT_TAB},
};

const char *sl_keys_named_list(void)
{
    return "<left> <right> <up> <down> <esc> <space> <lt> <gt> <s-left> <s-right> <s-up> "
           "<s-down> <pgdn> <pgup> <c-left> <c-right> <c-up> <c-down> <tab> <s-tab>";
}

const char *sl_keys_name(int key, char *buf, size_t size)
{
    for (size_t i = 0; i < sizeof named / sizeof named[0]; i++)
        if (named[i].key == key) {
            snprintf(buf, size, "<%s>", named[i].name);
            return buf;
        }
    if (key < 0x20 || key > 0x7e)
        return NULL;
    snprintf(buf, size, "%c", key);
    return buf;
}

int sl_keys_parse(const char *seq, int *keys, int max_keys, char *err, size_t errlen)
{
    int n = 0;
    for (const char *p = seq; *p;) {
        int key;
        if (*p == '<') {
            const char *end = strchr(p, '>');
            size_t len = end ? (size_t)(end - p - 1) : 0;
            key = -1;
            for (size_t i = 0; end && i < sizeof named / sizeof named[0]; i++)
                if (strlen(named[i].name) == len && strncmp(p + 1, named[i].name, len) == 0)
                    key = named[i].key;
            if (key < 0) {
                /* The token is shown with control bytes as '?': a name
                 * that spans a newline must not break the one-line
                 * message (found by fuzz/fuzz_keys.c). */
                char shown[41];
                size_t len_shown = end ? (size_t)(end - p + 1) : strnlen(p, 24);
                if (len_shown > 40)
                    len_shown = 40;
                for (size_t i = 0; i < len_shown; i++)
                    shown[i] = (p[i] >= 0x20 && p[i] <= 0x7e) ? p[i] : '?';
                shown[len_shown] = '\0';
                snprintf(err, errlen,
                         "--keys: unknown key '%s': expected a printable character or one of %s",
                         shown, sl_keys_named_list());
                return -1;
            }
            p = end + 1;
        } else {
            unsigned char c = (unsigned char)*p;
            if (c < 0x20 || c > 0x7e) {
                snprintf(err, errlen,
                         "--keys: byte 0x%02x at offset %d is not a printable key: expected ASCII "
                         "32-126 or a <name>",
                         c, (int)(p - seq));
                return -1;
            }
            key = c;
            p++;
        }
        if (n >= max_keys) {
            snprintf(err, errlen, "--keys: more than %d keys: expected a shorter sequence", max_keys);
            return -1;
        }
        keys[n++] = key;
    }
    return n;
}
