/* export_c.c - the frame as a standalone C program (see glcalls.h).
 *
 * The program is what a student would write after the lecture: one file,
 * GLUT, legacy GL, the slides' icosahedron and recursion.  Its text is
 * export/lab_program.c, a real C program that the build embeds line by
 * line; this file only fills that template's marked regions with the
 * frame and keeps its sphere's or its fan's branch (the template's
 * opening comment describes both marks).  The state calls come from
 * glcalls.c, the generator behind the window's panel, and the geometry
 * from the same tables and arithmetic as render.c's immediate path, so
 * the program's image equals shading-render's. */
#include "core/codegen/glcalls.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/scene/camera.h"
#include "core/math/decimal.h"
#include "core/image/file_write.h"
#include "core/geom/mesh.h"
#include "core/codegen/export_c.h"

/* export/lab_program.c, one line per element with its '\n', then NULL;
 * written into the build directory by cmake/embed_lines.cmake. */
extern const char *const sl_export_template[];

/* Text for inside a C comment: no comment end, no control bytes. */
static void comment_safe(char *dst, size_t size, const char *src)
{
    size_t n = 0;
    for (; src && *src && n + 1 < size; src++) {
        unsigned char c = (unsigned char)*src;
        bool bad = c < 0x20 || c == 0x7f || (c == '/' && n && dst[n - 1] == '*');
        dst[n] = bad ? '?' : (char)c;
        n++;
    }
    dst[n] = '\0';
}

typedef struct export_job {
    const sl_frame *f;
    const sl_calls *calls; /* the frame's list: the program makes its calls */
    int w, h;
    const char *origin; /* comment-safe */
    bool fan;           /* the fan of slides 33-38, else the sphere */
} export_job;

/* The regions of the template, each written in place of its default
 * text; `indent` is the indentation of the region's begin mark. */
static void write_header(sl_text_buf *b, const export_job *j, const char *indent)
{
    char name[SL_SCENE_NAME_MAX];
    (void)indent;
    comment_safe(name, sizeof name, j->f->scene->name);
    sl_text_buf_printf(b,
                       "/* Exported by shading-render %s (--export-c): the lab's state as a\n"
                       " * standalone program in the lecture's style.\n"
                       " *   %s\n"
                       " * Scene '%s', %s, %dx%d.\n"
                       " *   window:   cc -Wall THIS.c -lglut -lGL -lm && ./a.out\n"
                       " *   headless: cc -Wall -DSHADING_EXPORT_HEADLESS THIS.c -lOSMesa -lm\n"
                       " *             ./a.out out.ppm\n"
                       " */\n",
                       SHADING_VERSION, j->origin, name,
                       j->fan       ? "the fan of slides 33-38"
                       : j->f->faceted ? "flat (face normals)"
                       : j->f->depth   ? "subdivided, sphere normals"
                                       : "interpolated, sphere normals",
                       j->w, j->h);
}

static void write_size(sl_text_buf *b, const export_job *j, const char *indent)
{
    (void)indent;
    sl_text_buf_printf(b, "#define WIDTH %d\n#define HEIGHT %d\n", j->w, j->h);
}

/* mesh.c's faces rather than a copy, so the program draws the triangles
 * render.c draws, wound as they are. */
static void write_faces(sl_text_buf *b, const export_job *j, const char *indent)
{
    (void)j;
    (void)indent;
    for (int i = 0; i < 20; i++)
        sl_text_buf_printf(b, "%s{%u,%u,%u}%s", i % 5 == 0 ? "    " : " ",
                           (unsigned)sl_ico_faces[i][0], (unsigned)sl_ico_faces[i][1],
                           (unsigned)sl_ico_faces[i][2],
                           i == 19 ? "\n" : i % 5 == 4 ? ",\n" : ",");
}

static void write_subdivision(sl_text_buf *b, const export_job *j, const char *indent)
{
    (void)indent;
    sl_text_buf_printf(b,
                       "static int depth = %d;      /* subdivision depth (+ and -) */\n"
                       "static int faceted = %d;    /* 1: flat mode, a face normal per triangle */\n",
                       j->f->depth, j->f->faceted ? 1 : 0);
}

static void write_polygon(sl_text_buf *b, const export_job *j, const char *indent)
{
    (void)indent;
    sl_text_buf_printf(b, "static int line = %d;       /* glPolygonMode GL_LINE (p) */\n",
                       j->f->line ? 1 : 0);
}

/* The angles are variables, the ones the arrow keys and the camera keys
 * change. */
static void write_rotation(sl_text_buf *b, const export_job *j, const char *indent)
{
    char rx[32], ry[32], yw[32], pt[32];
    (void)indent;
    sl_text_buf_printf(b, "static GLfloat rot_x = %s, rot_y = %s; /* degrees (arrows) */\n",
                       sl_glcalls_float(j->f->rot_x, rx), sl_glcalls_float(j->f->rot_y, ry));
    sl_text_buf_printf(b, "static GLfloat yaw = %s, pitch = %s; /* the camera's orbit ([ ] { }) */\n",
                       sl_glcalls_float(j->f->camera.yaw, yw),
                       sl_glcalls_float(j->f->camera.pitch, pt));
}

/* reshape()'s projection, for the window's aspect: the list's glOrtho or
 * glFrustum, whose half size on the shorter side (+-1.5 in the plane
 * through the origin, +-1.5 * near / 6 at the frustum's near plane) is
 * scaled by the same a = w / h as sl_camera_projection scales it
 * (camera.h), so the numbers GL gets are render.c's. */
static void write_projection(sl_text_buf *b, const export_job *j, const char *in)
{
    const sl_call *k = NULL;
    for (int i = 0; i < j->calls->n && !k; i++)
        if (j->calls->v[i].op == SL_CALL_ORTHO || j->calls->v[i].op == SL_CALL_FRUSTUM)
            k = &j->calls->v[i];
    if (!k)
        return;
    char half[32], n[32], f[32];
    sl_decimal_double(j->w >= j->h ? k->d[3] : k->d[1], half);
    sl_decimal_double(k->d[4], n);
    sl_decimal_double(k->d[5], f);
    const char *call = k->op == SL_CALL_FRUSTUM ? "glFrustum" : "glOrtho";
    sl_text_buf_printf(b, "%sif (w >= h)\n%s    %s(-%s * a, %s * a, -%s, %s, %s, %s);\n", in, in,
                       call, half, half, half, half, n, f);
    sl_text_buf_printf(b, "%selse\n%s    %s(-%s, %s, -%s / a, %s / a, %s, %s);\n", in, in, call,
                       half, half, half, half, n, f);
}

/* init()'s body: the state, set once (lights' positions are not part of
 * it: they depend on the modelview, which display() sets). */
static void write_state(sl_text_buf *b, const export_job *j, const char *indent)
{
    sl_glcalls_state(b, j->calls, indent);
}

/* display()'s modelview, lights in their frames (camera.h), with the
 * angles as the program's variables so that the keys move them and a
 * model-frame light turns with the sphere. */
static void write_modelview(sl_text_buf *b, const export_job *j, const char *indent)
{
    sl_glcalls_modelview(b, j->calls, indent, true);
}

static const struct {
    const char *name;
    void (*write)(sl_text_buf *b, const export_job *j, const char *indent);
} regions[] = {
    {"header", write_header},
    {"size", write_size},
    {"faces", write_faces},
    {"subdivision", write_subdivision},
    {"polygon", write_polygon},
    {"rotation", write_rotation},
    {"projection", write_projection},
    {"state", write_state},
    {"modelview", write_modelview},
};

/* When `line` is a mark, a comment holding only "export: KIND NAME"
 * alone on its line after any indentation, copies NAME into name and
 * returns true. */
static bool is_mark(const char *line, const char *kind, char name[32])
{
    line += strspn(line, " ");
    const char *p = "/* export: ";
    size_t pl = strlen(p), kl = strlen(kind);
    if (strncmp(line, p, pl) != 0 || strncmp(line + pl, kind, kl) != 0 || line[pl + kl] != ' ')
        return false;
    const char *n = line + pl + kl + 1;
    size_t len = strcspn(n, " ");
    if (len == 0 || len >= 32 || strcmp(n + len, " */\n") != 0)
        return false;
    memcpy(name, n, len);
    name[len] = '\0';
    return true;
}

/* The directive line `line` is `word` (then the end of the line, or a
 * space and the rest). */
static bool is_directive(const char *line, const char *word)
{
    size_t n = strlen(word);
    return strncmp(line, word, n) == 0 && (line[n] == '\n' || line[n] == ' ');
}

/* Copies the template into b for job j: regions replaced, the branches of
 * SHADING_TEMPLATE_FAN resolved, every other line as it is.  False when
 * the template breaks its own rules (an unknown or unclosed region, an
 * unbalanced #if): the export tests and the one that compiles the
 * template keep that from ever shipping. */
static bool fill_template(sl_text_buf *b, const export_job *j)
{
    enum { MAX_NEST = 16 };
    struct {
        bool ours;  /* SHADING_TEMPLATE_FAN's: resolved here, never copied */
        bool outer; /* whether lines were kept where it opened */
        bool first; /* ours: whether its first branch is the one kept */
    } nest[MAX_NEST];
    int depth = 0;
    bool keep = true;
    for (const char *const *l = sl_export_template; *l; l++) {
        const char *line = *l;
        char name[32], end[32];
        if (is_mark(line, "begin", name)) {
            size_t r = 0, n = sizeof regions / sizeof regions[0];
            while (r < n && strcmp(regions[r].name, name) != 0)
                r++;
            char indent[32];
            size_t in = strspn(line, " ");
            if (r == n || in >= sizeof indent)
                return false;
            memcpy(indent, line, in);
            indent[in] = '\0';
            if (keep)
                regions[r].write(b, j, indent);
            /* Up to the end mark the lines are the template's default. */
            for (l++; *l && !is_mark(*l, "end", end); l++)
                ;
            if (!*l || strcmp(end, name) != 0)
                return false;
            continue;
        }
        bool fan_if = is_directive(line, "#ifdef SHADING_TEMPLATE_FAN");
        bool ours = fan_if || is_directive(line, "#ifndef SHADING_TEMPLATE_FAN");
        if (ours || strncmp(line, "#if", 3) == 0) {
            if (depth == MAX_NEST)
                return false;
            nest[depth].ours = ours;
            nest[depth].outer = keep;
            nest[depth].first = fan_if == j->fan;
            depth++;
            if (ours) {
                keep = keep && nest[depth - 1].first;
                continue;
            }
        } else if (strncmp(line, "#el", 3) == 0 || is_directive(line, "#endif")) {
            if (depth == 0)
                return false;
            bool endif = is_directive(line, "#endif");
            int top = depth - 1;
            if (endif)
                depth--;
            if (nest[top].ours) {
                if (!endif && !is_directive(line, "#else"))
                    return false; /* an #elif: the template has two branches, no more */
                keep = nest[top].outer && (endif || !nest[top].first);
                continue;
            }
        }
        /* A copied directive's branches were kept or dropped as one. */
        if (keep)
            sl_text_buf_printf(b, "%s", line);
    }
    return depth == 0;
}

char *sl_export_c(const sl_frame *f, int w, int h, const char *origin_raw)
{
    char origin[400];
    comment_safe(origin, sizeof origin, origin_raw);
    sl_calls *calls = malloc(sizeof *calls);
    if (!calls || !sl_glcalls_list(f, w, h, calls)) {
        free(calls);
        return NULL;
    }
    export_job j = {f, calls, w, h, origin, f->scene->object == SL_OBJECT_FAN};
    sl_text_buf b = {0};
    bool ok = fill_template(&b, &j) && !b.failed;
    free(calls);
    if (!ok) {
        sl_text_buf_free(&b);
        return NULL;
    }
    return b.s;
}

bool sl_export_c_write(const char *path, const sl_frame *f, int w, int h, const char *origin,
                       char *err, size_t errlen)
{
    char *text = sl_export_c(f, w, h, origin);
    if (!text) {
        snprintf(err, errlen, "out of memory writing the C export");
        return false;
    }
    /* file_write.c: atomic for a file, in place for "-" or a FIFO; the
     * mode follows the umask, like any file the program creates. */
    bool ok = sl_write_bytes(path, text, strlen(text), NULL, err, errlen);
    free(text);
    return ok;
}
