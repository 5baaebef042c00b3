/*
 * ini_lines.h - the line checks every INI format of the lab shares (scene
 * files, tours, exercises), before libinih parses a line.
 *
 * inih is lenient where a student's typo should be an error: it continues
 * a line that starts with a blank, takes ':' for '=', and silently skips a
 * line with neither.  Each format's reader hands inih its lines through
 * sl_ini_next, which cleans them (CR, a UTF-8 byte order mark, leading and
 * trailing blanks, comments from ';' or '#' anywhere), and the format then
 * checks them with the functions below, so all three formats refuse the
 * same mistakes with the same words.  Messages name what is wrong and what
 * was expected; the caller adds "FILE:LINE: ".
 */
#ifndef SHADING_INI_LINES_H
#define SHADING_INI_LINES_H

#include <stdbool.h>
#include <stddef.h>

#include "os/printf.h"

/* Where a reader is in its text. */
typedef struct sl_ini_text {
    const char *text;
    size_t len, pos;
    int line; /* the line last read, 1-based; 0 before the first */
} sl_ini_text;

typedef enum sl_ini_step {
    SL_INI_END = 0, /* no more lines */
    SL_INI_LINE,    /* str holds the cleaned line (may be empty) */
    SL_INI_ERROR,   /* why says what is wrong with the line */
} sl_ini_step;

/* Reads the next line into str (inih's buffer of num bytes; room is kept
 * for the "\n" sl_ini_end_line appends), cleaned as the opening comment
 * says; *cut (may be NULL) tells whether a comment was cut off, for formats
 * whose prose must not lose half a sentence. */
sl_ini_step sl_ini_next(sl_ini_text *t, char *str, int num, bool *cut, char *why,
                        size_t whylen);
/* A cleaned line that is not a section header: false with why when it is
 * not "key = value" or has no key before '='. */
bool sl_ini_check_pair(const char *str, char *why, size_t whylen);
/* false with why when the key holds ':' (inih would split there). */
bool sl_ini_check_colon(const char *str, char *why, size_t whylen);
/* "[name]" with nothing after it: the name, trimmed, into name (size
 * bytes); false with why when the header is not closed or has text after
 * it. */
bool sl_ini_header(const char *text, char *name, size_t size, char *why, size_t whylen);
/* Appends the newline inih needs to end the line. */
void sl_ini_end_line(char *str);

/* Prose a format keeps (a caption, a prompt, a hint) as the built-in font
 * can draw it: printable ASCII, 1 to max characters, not cut short by a
 * comment character (cut: sl_ini_next's).  Into out (max + 1 bytes); false
 * with why, "SEC key 'k' ...: expected ...". */
bool sl_ini_plain_text(const char *sec, const char *key, const char *value, bool cut, size_t max,
                       char *out, char *why, size_t whylen);

/* Where a format's reader is and how it fails: the part of its state that
 * every format keeps alike.  The format fills in file, err and errlen;
 * sl_ini_run keeps line and cut current, the format's header keeps
 * section, and sl_ini_fail_at sets failed. */
typedef struct sl_ini_where {
    const char *file; /* as named in messages */
    int line;         /* the line being read, 1-based */
    int section;      /* the format's own numbering */
    bool cut;         /* the current line had a comment cut off */
    bool failed;      /* true once a message was written */
    char *err;
    size_t errlen;
} sl_ini_where;

/* The format's one message, "FILE:LINE: " and fmt's, into err: the first
 * failure is the one reported, later ones are dropped. */
void sl_ini_fail_at(sl_ini_where *w, int line, const char *fmt, ...) SL_PRINTF(3, 4);

/* One format's reading, for the loop every format shares (sl_ini_run).
 * The format keeps its own state in ctx and says what a header means; the
 * loop reads, cleans and checks the lines, keeps at current for the
 * format's messages, and runs libinih over them. */
typedef struct sl_ini_loop {
    const char *text;
    size_t len;
    sl_ini_where *at;     /* the format's; at->section is no_section before the first */
    int no_section;
    const char *what;     /* "an exercise file of [exercises] and [exercise] sections" */
    const char *sections; /* "[tour] or [step]": what a key = value may not come before */
    void *ctx;
    void (*header)(void *ctx, const char *text); /* a "[...]" line */
    int (*handler)(void *ctx, const char *section, const char *name, const char *value);
    /* Both may be NULL.  end ends the last section once the text is read
     * (a header ends the others); empty then tells whether the file gave
     * none of what the format is for, which none words ("no [step]
     * section: expected ..."): a mistake, not an empty result. */
    void (*end)(void *ctx);
    bool (*empty)(void *ctx);
    const char *none;
} sl_ini_loop;

/* Prose (sl_ini_plain_text) read at the current line: false, having
 * failed at it, when the value is not such text. */
bool sl_ini_prose(sl_ini_where *at, const char *sec, const char *key, const char *value,
                  size_t max, char *out);

/* A format of one title section, given at most once, and item sections
 * that each start one thing to read (a tour's [tour] and its [step]s, an
 * exercise file's [exercises] and its [exercise]s). */
typedef struct sl_ini_titled {
    const char *title, *item; /* the two section names, "tour" and "step" */
    int title_sec, item_sec;  /* their numbers in at->section */
    void (*end)(void *ctx);   /* ends the item being read, if one is */
    void (*begin)(void *ctx); /* starts an item at at->line */
} sl_ini_titled;

/* Such a format's header (the loop's header calls it): ends the item
 * being read, then starts the title (its line into *title_line, 0 while
 * none) or a new item, and makes it at->section.  Fails on a header that
 * is not closed, names neither section, or gives the title again. */
void sl_ini_titled_header(const sl_ini_titled *f, sl_ini_where *at, int *title_line, void *ctx,
                          const char *text);

/* Text only (a control byte is the wrong file), then every line through
 * the checks above and libinih, then end and empty.  False once the
 * format has failed (at->err says why). */
bool sl_ini_run(const sl_ini_loop *l);

/* Reads the whole file at path into *text (malloc'd, *len bytes, no
 * terminator; the caller frees it) when it holds at most max bytes.  False
 * with one line naming the file (what: "scene file", "tour file", ...) and
 * what was wrong: it cannot be opened or read, it is over max bytes (the
 * formats are small text files: a larger one is a wrong path, not a
 * scene), or there is no memory. */
bool sl_ini_read_file(const char *path, const char *what, size_t max, char **text, size_t *len,
                      char *err, size_t errlen);

#endif
