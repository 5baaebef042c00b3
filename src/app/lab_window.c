/* lab_window.c - shading-lab's window: Draw, the screenshot and the mouse
 * on the panel and the plate (see lab_window.h). */
#define GL_GLEXT_PROTOTYPES 1
#include "app/lab_window.h"

#include <GL/gl.h>
#include <stdio.h>
#include <string.h>

#include "gl/compare.h"
#include "core/ui/exercise_layout.h"
#include "gl/exercise_view.h"
#include "platform/glut_shell.h"
#include "gl/lab_frame.h"
#include "gl/pixel_views.h"
#include "gl/plate_draw.h"
#include "core/image/png.h"
#include "gl/readback.h"
#include "core/image/shot.h"
#include "core/formats/state_file.h"
#include "gl/text.h"
#include "core/lab/tour.h"

/* A first frame at a depth that takes this long says so (a person
 * notices a pause of a tenth of a second). */
#define LAB_SLOW_BUILD_MS 100.0

static sl_box cell_of(int w, int h, int n, int i)
{
    sl_rect r = sl_compare_cell(w, h, n, i);
    return (sl_box){r.x, r.y, r.w, r.h};
}

/* The overlays for this window; figures NULL when only the cells count. */
void sl_window_layout(sl_window *a, const sl_hud_figures *fig, const char *code)
{
    /* The plate's cells, as the last frame drew them: whole cells, so
     * the HUD takes the rows kept below the grid, not the gaps between
     * spheres, and no cell's frame runs through its text. */
    sl_box keep[2 * SL_PLATE_MAX + 8]; /* read by sl_layout_make only */
    int nkeep = 0;
    const sl_plate_layout *p = &a->plate;
    for (int i = 0; a->lab.ov.plate && i < p->count && i < SL_PLATE_MAX; i++) {
        const sl_plate_cell *c = &p->cells[i];
        keep[nkeep++] = (sl_box){c->x, c->y, c->w, c->h};
    }
    /* An exercise's view (exercise_layout.h), in the cell the last layout
     * gave the picture: the HUD goes into the student's picture alone. */
    const sl_box P = a->layout.picture;
    sl_exercise_layout ex;
    sl_exercise_layout_make(&a->lab, NULL, P.x, P.y, P.w, P.h,
                            sl_text_scale(&a->lab.ov, a->width, a->height), &ex);
    sl_layout_in in = {&a->lab, a->width, a->height, {-1.0, NULL, NULL, NULL, NULL, NULL, NULL, NULL},
                       code, sl_compare_cell_count(&a->lab), cell_of, sl_compare_cell_label,
                       keep, nkeep, false, a->help_page};
    if (fig)
        in.fig = *fig;
    /* The caption's band is part of the picture's cell from the first
     * layout of a frame on (the one without figures). */
    in.fig.caption = sl_tour_caption(&a->lab);
    /* Its keep boxes; a key's message it shows whole (H's hint, . and ,'s
     * caption) is not said twice. */
    sl_exercise_layout_hud(&ex, &in, keep, (int)(sizeof keep / sizeof keep[0]));
    sl_layout_make(&in, &a->layout);
}

bool sl_window_help_key(sl_window *a, int key)
{
    if (!a->lab.ov.help) {
        a->help_page = 0;
        return false;
    }
    /* The pages of the help as the last frame laid it out (before the
     * first frame: one). */
    int pages = a->layout.help_pages > 0 ? a->layout.help_pages : 1;
    if (key == 'h' || key == SL_KEY_PAGE_DOWN) {
        if (a->help_page + 1 < pages) {
            a->help_page++;
            return true;
        }
        /* After the last page h closes the help (the lab's own h);
         * PgDn stays on it. */
        if (key == 'h')
            a->help_page = 0;
        return key != 'h';
    }
    if (key == SL_KEY_PAGE_UP) {
        if (a->help_page > 0)
            a->help_page--;
        return true;
    }
    return false;
}

/* The rows below the plate's grid kept for the HUD (plate.h), none
 * without one. */
static int plate_bottom(const sl_window *a)
{
    return a->lab.ov.hud ? sl_plate_hud_rows(sl_text_scale(&a->lab.ov, a->width, a->height))
                         : 0;
}

/* The plate's pages at the picture's size now (the last layout's cell,
 * or the window before the first). */
static int plate_pages(const sl_window *a)
{
    sl_box c = a->layout.picture;
    int w = c.w > 0 ? c.w : a->width, h = c.h > 0 ? c.h : a->height;
    int char_w, line_h, descent;
    sl_plate_font(sl_text_scale(&a->lab.ov, a->width, a->height), &char_w, &line_h, &descent);
    sl_plate_layout l;
    sl_plate_layout_make(w, h, plate_bottom(a), char_w, line_h, descent, 0, &l);
    return l.pages;
}

const char *sl_window_plate_key(sl_window *a, int key, char *msg, size_t len)
{
    if (key != 'P' || !a->lab.ov.plate)
        return NULL;
    int pages = plate_pages(a);
    if (a->plate_page + 1 >= pages) {
        a->plate_page = 0;
        return NULL; /* the last page: the lab's P closes the plate */
    }
    a->plate_page++;
    sl_plate_page_text(a->plate_page, pages, msg, len);
    return msg;
}

const char *sl_window_plate_opened(sl_window *a, char *msg, size_t len)
{
    a->plate_page = 0;
    int pages = plate_pages(a);
    if (!a->lab.ov.plate || pages < 2)
        return NULL;
    sl_plate_page_text(0, pages, msg, len);
    return msg;
}

const char *sl_window_plate_hint(const sl_window *a, char *buf, size_t len)
{
    if (!a->lab.ov.plate || a->plate.pages < 2)
        return NULL;
    sl_plate_page_text(a->plate.page, a->plate.pages, buf, len);
    return buf;
}

void sl_window_title(sl_window *a)
{
    char title[160];
    sl_hud_title(&a->lab, title, sizeof title);
    sl_shell_title(title);
}

/* --- Draw ------------------------------------------------------------ */

/* Every mesh the cache has built: a test sees that a depth visited twice
 * was built once, a frame that a key's depth took long to build. */
static unsigned mesh_builds(sl_window *a)
{
    const sl_mesh_cache *mc = sl_renderer_meshes(a->renderer);
    unsigned n = 0;
    for (int k = 0; k < SL_MESH_KIND_COUNT; k++)
        for (int d = 0; d <= SL_MESH_MAX_DEPTH; d++)
            n += mc->builds[k][d];
    return n;
}

/* The picture alone, into the w x h rectangle at the window's origin:
 * what the picture's cell shows, and what a screenshot holds. */
bool sl_window_picture(sl_window *a, int w, int h)
{
    char err[512];
    unsigned before = mesh_builds(a);
    double t0 = sl_now_ms();
    bool ok = a->lab.ov.plate
                  ? sl_plate_draw(a->renderer, &a->lab, w, h, plate_bottom(a),
                                  sl_text_scale(&a->lab.ov, a->width, a->height), a->plate_page,
                                  &a->plate, err, sizeof err)
                  : sl_render_lab(a->renderer, &a->lab, w, h, err, sizeof err);
    if (!ok) {
        fprintf(stderr, "shading-lab: %s\n", err);
        a->status = 1;
        sl_shell_quit();
        return false;
    }
    if (mesh_builds(a) != before) {
        /* A first frame at a depth builds the mesh and compiles its
         * list, once; the message belongs to the key that asked. */
        glFinish();
        double ms = sl_now_ms() - t0;
        char msg[96];
        snprintf(msg, sizeof msg, "depth %d mesh built once in %.0f ms", a->lab.s.depth, ms);
        if (ms >= LAB_SLOW_BUILD_MS) {
            sl_note_set(&a->build, msg, a->keys, sl_now_ms());
            sl_shell_redraw_after(SL_HUD_NOTE_MS);
        }
        a->built_now = true;
    }
    return true;
}

void sl_window_trace(sl_window *a, double picture_ms)
{
    const sl_state *s = &a->lab.s;
    /* picture_ms is the figure this frame's HUD shows. */
    printf("frame %lu keys=%lu mode=%s depth=%d rotate=%g,%g polygon=%s compare=%d "
           "size=%dx%d mesh_builds=%u picture=%dx%d picture_ms=%.1f\n",
           a->frames, a->keys, sl_mode_name(s->mode), s->depth, (double)s->rot_x,
           (double)s->rot_y, s->line ? "line" : "fill", a->lab.ov.compare ? 1 : 0, a->width,
           a->height, mesh_builds(a), a->layout.picture.w, a->layout.picture.h, picture_ms);
    if (a->exercise_drawn) {
        char line[256];
        printf("%s\n", sl_exercise_check_line(sl_exercise_shown(&a->lab), &a->match, line,
                                              sizeof line));
        /* The view's texts as this frame drew them (the same layout). */
        sl_exercise_layout ex;
        const sl_box P = a->layout.picture;
        sl_exercise_layout_make(&a->lab, &a->match, 0, 0, P.w, P.h,
                                sl_text_scale(&a->lab.ov, a->width, a->height), &ex);
        for (int i = 0; i < ex.nlines; i++)
            printf("view %s\n", ex.lines[i].text);
    }
    for (int i = 0; i < a->layout.nlines; i++)
        if (a->layout.lines[i].kind == SL_BOX_HUD)
            printf("hud %s\n", a->layout.lines[i].text);
        else if (a->layout.lines[i].kind == SL_BOX_CAPTION)
            printf("caption %s\n", a->layout.lines[i].text);
    fflush(stdout);
}

void sl_window_bench(sl_window *a)
{
    /* The first frame builds the mesh: timing starts after it. */
    if (a->frames == 1)
        a->bench_t0 = sl_now_ms();
    if (--a->bench_left > 0) {
        sl_shell_redraw();
        return;
    }
    double s = (sl_now_ms() - a->bench_t0) / 1000.0;
    int timed = a->bench_total - 1;
    printf("frames=%d\nseconds=%.3f\nfps=%.1f\nframe_ms=%.3f\n", timed, s, timed / s,
           1000.0 * s / timed);
    fflush(stdout);
    sl_shell_quit();
}

/* Saves the picture at the window's size, without overlays, as the first
 * free lab-NNNN.png in the working directory and the state beside it as
 * lab-NNNN.ini (shot.h); the absolute path goes to stdout and the HUD. */
void sl_window_save(sl_window *a)
{
    char err[512], msg[2 * SL_HUD_TEXT_MAX];
    sl_image img = {0};
    sl_shot shot;
    if (!sl_window_picture(a, a->width, a->height))
        return;
    glReadBuffer(GL_BACK); /* the picture just drawn */
    bool ok = sl_read_rgb(0, 0, a->width, a->height, &img, err, sizeof err) &&
              sl_shot_reserve(&shot, err, sizeof err);
    if (ok && !(ok = sl_png_write(shot.name, &img, err, sizeof err)))
        sl_shot_release(&shot);
    /* --scene lab-NNNN.ini reopens the state. */
    ok = ok && sl_state_save(shot.ini, &a->lab, a->width, a->height, NULL, err, sizeof err);
    if (ok) {
        printf("saved %s\n", shot.path);
        fflush(stdout);
        snprintf(msg, sizeof msg, "saved %.200s (and .ini)", shot.path);
    } else {
        fprintf(stderr, "shading-lab: cannot save a screenshot: %s\n", err);
        snprintf(msg, sizeof msg, "screenshot failed: see the terminal");
    }
    sl_note_set(&a->note, msg, a->keys, sl_now_ms());
    sl_image_free(&img);
}

/* A left press on the plate picks a material (as t presses); on the code
 * panel it grabs a number; anywhere else it turns the model (the shell). */
bool sl_window_press(sl_window *a, int x, int y, bool shift, void (*key)(void *, int))
{
    sl_box c = a->layout.picture, s = a->layout.side;
    int material;
    if (a->lab.ov.plate && x < c.x + c.w && y < c.y + c.h &&
        sl_plate_pick(&a->plate, x - c.x, y - c.y, &material)) {
        for (int n = sl_plate_choose_keys(&a->lab, material); n > 0; n--)
            key(a, 't');
        return true;
    }
    if (a->layout.side_kind != SL_BOX_CODE || x < s.x || y < s.y || x >= s.x + s.w ||
        y >= s.y + s.h)
        return false;
    sl_panel panel;
    if (!sl_panel_build(&a->lab, c.w, c.h, &panel))
        return true;
    int hit = sl_panel_hit(&panel, &a->panel, x, y);
    if (hit >= 0) {
        a->drag_field = panel.spans[hit].field;
        a->lab.ov.panel = a->drag_field;
        a->drag_start = sl_panel_get(&a->lab, a->drag_field);
        a->drag_y0 = y;
        a->drag_fine = shift;
        sl_shell_redraw();
    }
    sl_panel_free(&panel);
    return true;
}

void sl_window_drag(sl_window *a, int y)
{
    if (a->drag_field.kind == 0)
        return;
    const char *msg = sl_panel_drag(&a->lab, a->drag_field, a->drag_start, y - a->drag_y0,
                                    a->drag_fine);
    sl_note_set(&a->note, msg, a->keys, sl_now_ms());
    sl_shell_redraw();
}

void sl_window_release(sl_window *a)
{
    a->drag_field.kind = 0;
}

