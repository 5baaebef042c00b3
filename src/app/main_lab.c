/*
 * main_lab.c - shading-lab: the lab in a freeglut window.
 *
 * Init (flags, window) / Update (a key: sl_lab_key, then what it asks for)
 * / Draw (the picture in its cell, then the overlays hud.h lays out) /
 * De-init.  GLUT's callbacks and the mouse are glut_shell.c's: they arrive
 * here as key codes, so --keys replays whatever the window did.  The
 * picture is lab_frame.c's, the code shading-render runs, so a window
 * capture equals the headless image of the same state.
 * Exit: 0 quit, 1 runtime failure, 2 bad usage or input.
 */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>

#include "core/formats/cli.h"
#include "core/formats/cli_usage.h"
#include "gl/exercise_view.h"
#include "gl/panel_draw.h"
#include "platform/glut_shell.h"
#include "core/lab/keys/lab_lessons.h"
#include "app/lab_window.h"
#include "gl/pixel_views.h"
#include "gl/text.h"
#include "core/lab/tour.h"
#include "core/lab/keys.h"

/* --- Draw ------------------------------------------------------------ */

static void on_draw(void *p)
{
    sl_window *a = p;
    if (!a->renderer)
        return;
    /* O: light 0 turns by the time since the last frame, so its speed is
     * the same at any frame rate (lab_lessons.h); the next frame is asked
     * for at about 60 Hz while it moves. */
    if (a->lab.ov.light_orbit) {
        double now = sl_now_ms();
        if (a->orbit_ms > 0.0)
            sl_lab_turn_light(&a->lab, SL_LAB_ORBIT_DEG_PER_S * (now - a->orbit_ms) / 1000.0);
        a->orbit_ms = now;
        sl_shell_redraw_after(16.0);
    } else {
        a->orbit_ms = 0.0;
    }
    char err[256];
    sl_panel code = {0};
    if (a->lab.ov.glcalls && !sl_panel_build(&a->lab, a->width, a->height, &code))
        code.text = NULL;
    sl_window_layout(a, NULL, code.text);
    sl_box cell = a->layout.picture;
    glDisable(GL_SCISSOR_TEST);
    glViewport(0, 0, a->width, a->height);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    sl_error_figures ef;
    bool ef_ok = false;
    double t0 = sl_now_ms();
    if (a->lab.ov.error_hud && a->lab.ov.hud && !a->lab.ov.compare && cell.w > 0) {
        /* e: the figures of what the view shows, measured by drawing its
         * geometry once more and reading it back; the picture draws over. */
        sl_frame ef_frame = sl_frame_for(&a->lab, a->lab.s.mode);
        /* In an exercise, at the size it is graded at (when the window
         * holds it), so the figure is the one its hints quote. */
        const sl_exercise *ex = sl_exercise_shown(&a->lab);
        bool fits = ex && ex->width <= a->width && ex->height <= a->height;
        ef_ok = sl_render_error_figures(a->renderer, &ef_frame, fits ? ex->width : cell.w,
                                        fits ? ex->height : cell.h, &ef, err, sizeof err);
    }
    /* An exercise: its target and the student's picture side by side,
     * compared (exercise_view.h); else the picture alone. */
    a->exercise_drawn = false;
    if (cell.w > 0 && cell.h > 0 && sl_exercise_shown(&a->lab)) {
        if (!sl_exercise_view_draw(a->renderer, &a->lab, 0, 0, cell.w, cell.h, a->width,
                                   a->height, &a->match, err, sizeof err)) {
            fprintf(stderr, "shading-lab: %s\n", err);
            a->status = 1;
            sl_shell_quit();
            return;
        }
        a->exercise_drawn = true;
    } else if (cell.w > 0 && cell.h > 0 && !sl_window_picture(a, cell.w, cell.h)) {
        return;
    }
    /* The figure is this frame's: the picture is finished before the HUD
     * that shows its time is laid out. */
    glFinish();
    double picture_ms = sl_now_ms() - t0;
    double now = sl_now_ms();
    sl_adaptive_info ai = sl_render_adaptive_info(a->renderer);
    sl_hud_figures fig = {picture_ms, sl_note_text(&a->note, a->keys, now),
                          sl_note_text(&a->build, a->keys, now), ef_ok ? &ef : NULL,
                          a->follow.start_on ? a->follow.reason : NULL, sl_tour_caption(&a->lab),
                          &ai, NULL};
    /* The plate's pages, as the last frame laid them out, while no
     * message says the same. */
    char pages[64];
    if (!fig.message)
        fig.pages = sl_window_plate_hint(a, pages, sizeof pages);
    sl_panel_free(&code);
    if (a->lab.ov.glcalls && !sl_panel_build(&a->lab, cell.w, cell.h, &code))
        code.text = NULL;
    sl_window_layout(a, &fig, code.text);
    sl_panel_free(&code);
    if (a->layout.side_kind == SL_BOX_CODE) {
        sl_box b = a->layout.side;
        sl_panel_draw_lab(&a->lab, cell.w, cell.h, a->width, a->height, b.x, b.y, b.w, b.h,
                          &a->panel);
    }
    sl_text_draw_layout(&a->layout);
    sl_shell_swap();
    a->frames++;
    /* The tests capture the window after the trace line: the frame must
     * have reached the X server by then. */
    if (a->trace || a->bench_left > 0)
        glFinish();
    if (a->trace)
        sl_window_trace(a, picture_ms);
    if (a->bench_left > 0)
        sl_window_bench(a);
    else if (a->built_now)
        sl_shell_redraw(); /* so the figure shows a frame, not the build */
    a->built_now = false;
}

/* --- Update ---------------------------------------------------------- */

static void on_key(void *p, int key)
{
    sl_window *a = p;
    if (!a->renderer)
        return;
    if (sl_window_help_key(a, key)) {
        /* A page of the help: the window's, not the lab's state. */
        a->keys++;
        if (a->trace) {
            char name[16];
            const char *n = sl_keys_name(key, name, sizeof name);
            printf("key %d name=%s flags=0 help_page=%d\n", key, n ? n : "?", a->help_page + 1);
            fflush(stdout);
        }
        sl_shell_redraw();
        return;
    }
    char page_msg[160];
    const char *turned = sl_window_plate_key(a, key, page_msg, sizeof page_msg);
    sl_action act = {SL_ACT_REDRAW, turned};
    if (!turned) {
        act = sl_lab_key(&a->lab, key);
        /* The plate's pages are the window's, as the help's are. */
        const char *opened =
            key == 'P' ? sl_window_plate_opened(a, page_msg, sizeof page_msg) : NULL;
        if (opened)
            act.message = opened;
    }
    a->keys++;
    sl_note_set(&a->note, act.message, a->keys, sl_now_ms());
    sl_depth_follow_update(&a->follow, &a->lab, key, a->width, a->height);
    if (a->trace) {
        char name[16];
        const char *n = sl_keys_name(key, name, sizeof name);
        printf("key %d name=%s flags=%u%s%s\n", key, n ? n : "?", act.flags,
               act.message ? " message=" : "", act.message ? act.message : "");
        fflush(stdout);
    }
    if (act.flags & SL_ACT_SAVE)
        sl_window_save(a);
    if (act.flags & SL_ACT_QUIT) {
        /* The context is current in a callback: free the GL objects now. */
        sl_renderer_destroy(a->renderer, true);
        a->renderer = NULL;
        sl_shell_quit();
        return;
    }
    sl_window_title(a);
    /* Every key redraws (saving drew into the back buffer); a message
     * goes when its time is up. */
    sl_shell_redraw();
    if (a->note.set)
        sl_shell_redraw_after(SL_HUD_NOTE_MS);
}

static void on_resize(void *p, int w, int h)
{
    sl_window *a = p;
    a->width = w;
    a->height = h;
    if (sl_depth_follow_update(&a->follow, &a->lab, -1, w, h))
        sl_window_title(a);
    sl_shell_redraw();
}

/* A left press: the plate's spheres and the code panel's numbers are the
 * window's; anywhere else the shell turns the drag into keys. */
static bool on_press(void *p, int x, int y, bool shift)
{
    return sl_window_press(p, x, y, shift, on_key);
}

static void on_drag(void *p, int x, int y)
{
    (void)x;
    sl_window_drag(p, y);
}

static void on_release(void *p)
{
    sl_window_release(p);
}

/* The window manager's close button: the context still exists here. */
static void on_closing(void *p)
{
    sl_window *a = p;
    sl_renderer_destroy(a->renderer, true);
    a->renderer = NULL;
}

/* --- Init / De-init -------------------------------------------------- */

int main(int argc, char **argv)
{
    char err[512];
    static sl_window app; /* static for its size; reached through the shell's hooks */
    static sl_cli cli;
    if (!sl_cli_parse(argc, argv, SL_FRONT_LAB, &cli, err, sizeof err)) {
        fprintf(stderr, "shading-lab: %s\n", err);
        return 2;
    }
    if (cli.help || cli.version) {
        if (cli.help)
            sl_cli_usage(stdout, SL_FRONT_LAB);
        else
            printf("shading-lab %s\n", SHADING_VERSION);
        return 0;
    }
    app.lab = cli.lab;
    /* --tour FILE opens on its first step, its caption shown (it used to
     * open on the plain scene with no word that PgDn starts the tour). */
    if (app.lab.tour && app.lab.s.tour_step == 0 && sl_tour_apply(app.lab.tour, 1, &app.lab))
        sl_note_set(&app.note, "the tour: PgDn the next step, PgUp the one before", 0,
                    sl_now_ms());
    app.width = cli.width;
    app.height = cli.height;
    app.trace = cli.trace;
    app.follow.start_on = app.follow.on = cli.depth_auto;
    snprintf(app.follow.reason, sizeof app.follow.reason, "%s", cli.depth_reason);
    app.bench_left = app.bench_total = cli.bench_frames;
    app.renderer = sl_renderer_create();
    if (!app.renderer) {
        fprintf(stderr, "shading-lab: out of memory\n");
        return 1;
    }
    sl_shell_hooks hooks = {&app, on_draw, on_key, on_resize, on_press, on_drag, on_release,
                            on_closing, &app.status};
    char title[160];
    sl_hud_title(&app.lab, title, sizeof title);
    if (!sl_shell_open(argv[0], cli.width, cli.height, title, &hooks, err, sizeof err)) {
        fprintf(stderr, "shading-lab: %s\n", err);
        sl_renderer_destroy(app.renderer, false);
        return 1;
    }
    if (app.trace) {
        sl_shell_describe(err, sizeof err);
        printf("window %dx%d %s\n", cli.width, cli.height, err);
        fflush(stdout);
    }
    sl_shell_run();
    /* De-init: the main loop has destroyed the window on its way out
     * (GLUT_ACTION_GLUTMAINLOOP_RETURNS); q or the close button freed the
     * renderer's GL objects while the context still existed. */
    sl_renderer_destroy(app.renderer, false);
    sl_cli_free(&cli);
    return app.status;
}
