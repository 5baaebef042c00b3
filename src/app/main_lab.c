/*
 * main_lab.c - shading-lab: the lab in a freeglut window.
 *
 * Init (flags, window) / Update (GLUT callbacks -> sl_lab_key -> actions)
 * / Draw (sl_render_lab, then the HUD) / De-init.  The callbacks only turn
 * GLUT's arguments into a key for lab.c and carry out its answer; the
 * picture is lab_frame.c's (render.c's frames), the same code shading-render
 * runs, so a window capture equals the headless image of the same state.
 *
 * Links freeglut + libGL and never OSMesa (DESIGN.md: one GL per process).
 * Exit: 0 quit, 1 runtime failure, 2 bad usage or input.
 */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/freeglut.h>
#include <GL/gl.h>
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "shading/cli.h"
#include "shading/compare.h"
#include "shading/glcalls.h"
#include "shading/image.h"
#include "shading/lab_frame.h"
#include "shading/mesh.h"
#include "shading/pixel_views.h"
#include "shading/png.h"
#include "shading/readback.h"
#include "shading/reference.h"
#include "shading/render.h"
#include "shading/text.h"

/* Mesh builds longer than this are shown in the HUD (a person notices a
 * pause of a tenth of a second). */
#define LAB_SLOW_BUILD_MS 100.0
/* Screenshot names lab-0001.png ... lab-9999.png. */
#define LAB_MAX_SHOTS 9999

/* Everything the window needs, in one struct reached through freeglut's
 * window data (glutSetWindowData), so there are no file-scope globals. */
typedef struct lab_app {
    sl_lab lab;
    sl_renderer *renderer;
    int width, height;     /* the window's size, from the reshape callback */
    int window;
    bool trace;
    const char *message;   /* the key handler's last message, until the next key */
    double frame_ms;       /* the last frame, render + HUD + swap */
    double slow_build_ms;  /* the last mesh that took long to build, or 0 */
    int slow_build_depth;
    bool built_now;        /* this frame built a mesh: its time is not a frame's */
    unsigned long frames, keys;
    int bench_left;        /* --bench-frames still to draw; 0 off */
    int bench_total;
    double bench_t0;
    int status;            /* the exit status main returns */
    bool depth_auto;       /* --depth auto: the HUD says which depth and why */
    char depth_reason[SL_AUTO_REASON_MAX];
    sl_error_figures errfig; /* e: the last frame's figures (reference.h) */
    bool errfig_ok;
} lab_app;

static lab_app *app_of_window(void)
{
    return glutGetWindowData();
}

static void set_title(const lab_app *a)
{
    char title[128];
    if (a->lab.ov.compare)
        snprintf(title, sizeof title, "shading-lab: compare, depth %d", a->lab.s.depth);
    else if (a->lab.s.mode == SL_MODE_SUBDIVIDE)
        snprintf(title, sizeof title, "shading-lab: %s, depth %d", sl_mode_name(a->lab.s.mode),
                 a->lab.s.depth);
    else
        snprintf(title, sizeof title, "shading-lab: %s (subdivide depth %d)",
                 sl_mode_name(a->lab.s.mode), a->lab.s.depth);
    glutSetWindowTitle(title);
}

/* --- Draw ------------------------------------------------------------ */

static void hud_text(int x, int y, const char *s, const float rgb[3])
{
    glColor3fv(rgb);
    glWindowPos2i(x, y);
    glutBitmapString(GLUT_BITMAP_9_BY_15, (const unsigned char *)s);
}

/* Translucent black behind the text keeps it legible on the lit sphere,
 * on the black background and on the line-mode wireframe alike. */
static void hud_panel(int x, int y, int w, int h)
{
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.0f, 0.0f, 0.0f, 0.7f);
    glRecti(x, y, x + w, y + h);
    glDisable(GL_BLEND);
}

#define HUD_LINE 17 /* GLUT_BITMAP_9_BY_15 plus two pixels */

static void draw_hud(const lab_app *a)
{
    static const float white[3] = {1.0f, 1.0f, 1.0f};
    static const float yellow[3] = {1.0f, 0.85f, 0.2f};
    static const float grey[3] = {0.7f, 0.7f, 0.7f};
    const sl_lab *l = &a->lab;
    /* In the compare view the counts are the subdivided sphere's: the
     * other cells are the 20-face icosahedron. */
    sl_frame f = sl_frame_for(l, l->ov.compare ? SL_MODE_SUBDIVIDE : l->s.mode);
    char lines[10][SL_AUTO_REASON_MAX];
    int n = 0;
    if (l->ov.compare)
        /* Short, to fit the grid's empty cell (see below). */
        snprintf(lines[n++], sizeof lines[0], "compare view, depth %d", l->s.depth);
    else
        snprintf(lines[n++], sizeof lines[0], "mode %s  depth %d", sl_mode_name(l->s.mode),
                 f.depth);
    if (a->depth_auto) /* chosen for the start size (depth_auto.h) */
        snprintf(lines[n++], sizeof lines[0], "%s", a->depth_reason);
    snprintf(lines[n++], sizeof lines[0], "%llu triangles  %llu vertices",
             (unsigned long long)sl_icosphere_triangles(f.depth),
             (unsigned long long)sl_icosphere_vertices(f.depth));
    snprintf(lines[n++], sizeof lines[0], "polygon %s  scene %s", l->s.line ? "line" : "fill",
             l->s.scene.name);
    snprintf(lines[n++], sizeof lines[0], "%.1f ms per frame  %.0f fps", a->frame_ms,
             a->frame_ms > 0.0 ? 1000.0 / a->frame_ms : 0.0);
    if (a->errfig_ok) {
        const sl_error_figures *e = &a->errfig;
        snprintf(lines[n++], sizeof lines[0], "vs reference: rmse %.2f  max %d  psnr %.1f dB",
                 e->rmse, e->max, e->psnr);
        snprintf(lines[n++], sizeof lines[0], "interior rmse %.2f  max %d  silhouette %ld px",
                 e->interior_rmse, e->interior_max, e->silhouette_px);
    }
    if (a->slow_build_ms > 0.0)
        snprintf(lines[n++], sizeof lines[0], "depth %d mesh built once in %.0f ms",
                 a->slow_build_depth, a->slow_build_ms);
    int msg_line = -1;
    if (a->message) {
        msg_line = n;
        snprintf(lines[n++], sizeof lines[0], "%s", a->message);
    }
    snprintf(lines[n++], sizeof lines[0], "h: keys");

    int wmax = 0;
    for (int i = 0; i < n; i++) {
        int lw = glutBitmapLength(GLUT_BITMAP_9_BY_15, (const unsigned char *)lines[i]);
        if (lw > wmax)
            wmax = lw;
    }
    /* The compare view labels its cells at their top-left corners, so
     * there the HUD goes to the bottom, into the grid's empty cell when
     * it has one (five modes in a 3x2 grid), so it hides no mode. */
    int top = l->ov.compare ? n * HUD_LINE + 10 : a->height - 6;
    int x0 = 4;
    if (l->ov.compare) {
        sl_mode modes[SL_MODE_COUNT];
        int count = sl_compare_modes(modes, SL_MODE_COUNT);
        sl_rect last = sl_compare_cell(a->width, a->height, count, count - 1);
        if (count > 0 && last.y == 0 && last.x + last.w + 4 + wmax + 12 <= a->width)
            x0 = last.x + last.w + 4;
    }
    hud_panel(x0, top - n * HUD_LINE - 4, wmax + 12, n * HUD_LINE + 8);
    for (int i = 0; i < n; i++)
        hud_text(x0 + 6, top - (i + 1) * HUD_LINE + 4, lines[i],
                 i == msg_line ? yellow : (i == n - 1 ? grey : white));
}

static void help_text(int x, int y, const char *s, const float rgb[3])
{
    glColor3fv(rgb);
    glWindowPos2i(x, y);
    glutBitmapString(GLUT_BITMAP_8_BY_13, (const unsigned char *)s);
}

#define HELP_LINE 14 /* GLUT_BITMAP_8_BY_13 plus one pixel */
#define HELP_MAX_ROWS 96

/* Every key of lab.c's table, rows with the same text folded into one, in
 * as many columns as the window's height needs (the table grows as
 * issues add keys). */
static void draw_help(const lab_app *a)
{
    static const float white[3] = {1.0f, 1.0f, 1.0f};
    static const float cyan[3] = {0.5f, 0.9f, 1.0f};
    size_t count;
    const sl_key_info *keys = sl_lab_keys(&count);
    char names[HELP_MAX_ROWS][48];
    const char *whats[HELP_MAX_ROWS];
    int n = 0;
    for (size_t i = 0; i < count; i++) {
        if (n > 0 && strcmp(whats[n - 1], keys[i].what) == 0) {
            size_t len = strlen(names[n - 1]);
            snprintf(names[n - 1] + len, sizeof names[0] - len, " %s", keys[i].name);
            continue;
        }
        if (n == HELP_MAX_ROWS)
            break;
        snprintf(names[n], sizeof names[0], "%s", keys[i].name);
        whats[n++] = keys[i].what;
    }
    int fit = (a->height - 2 * 8) / HELP_LINE - 1; /* rows below the title */
    int per_col = fit < 1 ? 1 : fit;
    int cols = (n + per_col - 1) / per_col;
    if (cols < 1)
        cols = 1;
    per_col = (n + cols - 1) / cols;
    int name_w[8] = {0}, col_w[8] = {0}, pw = 0;
    if (cols > 8)
        cols = 8;
    for (int c = 0; c < cols; c++) {
        int what_w = 0;
        for (int i = c * per_col; i < n && i < (c + 1) * per_col; i++) {
            int nw = glutBitmapLength(GLUT_BITMAP_8_BY_13, (const unsigned char *)names[i]);
            int ww = glutBitmapLength(GLUT_BITMAP_8_BY_13, (const unsigned char *)whats[i]);
            name_w[c] = nw > name_w[c] ? nw : name_w[c];
            what_w = ww > what_w ? ww : what_w;
        }
        col_w[c] = name_w[c] + 10 + what_w + 20;
        pw += col_w[c];
    }
    pw += 4;
    int ph = (per_col + 1) * HELP_LINE + 12;
    int x = (a->width - pw) / 2, y = (a->height - ph) / 2;
    if (x < 0)
        x = 0;
    if (y < 0)
        y = 0;
    hud_panel(x, y, pw, ph);
    int top = y + ph - HELP_LINE - 2;
    help_text(x + 12, top, "keys (h closes this)", white);
    int cx = x + 12;
    for (int c = 0; c < cols; c++) {
        int row_y = top;
        for (int i = c * per_col; i < n && i < (c + 1) * per_col; i++) {
            row_y -= HELP_LINE;
            help_text(cx, row_y, names[i], cyan);
            help_text(cx + name_w[c] + 10, row_y, whats[i], white);
        }
        cx += col_w[c];
    }
}

/* The picture without any overlay: what screenshots and captures hold. */
static bool draw_picture(lab_app *a)
{
    char err[512];
    if (!a->renderer)
        return false;
    sl_mesh_cache *mc = sl_renderer_meshes(a->renderer);
    sl_frame f = sl_frame_for(&a->lab, a->lab.s.mode);
    sl_mesh_kind kind = f.faceted ? SL_MESH_FACETED : SL_MESH_SMOOTH;
    bool was_built = mc->built[kind][f.depth];
    double t0 = sl_now_ms();
    if (!sl_render_lab(a->renderer, &a->lab, a->width, a->height, err, sizeof err)) {
        fprintf(stderr, "shading-lab: %s\n", err);
        a->status = 1;
        glutLeaveMainLoop();
        return false;
    }
    if (!was_built && mc->built[kind][f.depth]) {
        /* The first frame at a depth builds the mesh and compiles its
         * display list; both happen once, and the HUD says how long. */
        glFinish();
        double ms = sl_now_ms() - t0;
        a->slow_build_ms = ms >= LAB_SLOW_BUILD_MS ? ms : 0.0;
        a->slow_build_depth = f.depth;
        a->built_now = true;
    }
    return true;
}

static void on_display(void)
{
    lab_app *a = app_of_window();
    if (!a || !a->renderer)
        return;
    double t0 = sl_now_ms();
    /* e: the figures of what the view shows, measured by drawing its
     * geometry once more and reading it back; the picture draws over it. */
    a->errfig_ok = false;
    if (a->lab.ov.error_hud && a->lab.ov.hud && !a->lab.ov.compare) {
        char err[256];
        sl_frame ef = sl_frame_for(&a->lab, a->lab.s.mode);
        a->errfig_ok = sl_render_error_figures(a->renderer, &ef, a->width, a->height,
                                               &a->errfig, err, sizeof err);
    }
    if (!draw_picture(a))
        return;
    /* g: the frame's GL calls (glcalls.h) over the top-right, under the
     * HUD and help; like them, never in a screenshot. */
    if (a->lab.ov.glcalls && !a->lab.ov.compare) {
        sl_frame gf = sl_frame_for(&a->lab, a->lab.s.mode);
        /* Below the HUD's usual six lines (more only with a message and
         * figures), which would otherwise hide the panel's top. */
        int below = a->lab.ov.hud ? 6 * HUD_LINE + 14 : 0;
        sl_glcalls_draw(&gf, a->width, a->height, below);
    }
    if (a->lab.ov.hud || a->lab.ov.help)
        sl_text_begin(a->width, a->height);
    /* The help replaces the HUD while it shows: both would not fit in
     * the default window. */
    if (a->lab.ov.help)
        draw_help(a);
    else if (a->lab.ov.hud)
        draw_hud(a);
    glutSwapBuffers();
    a->frames++;
    if (a->trace || a->bench_left > 0) {
        /* The tests capture the window after this line: the frame must
         * have reached the X server by then. */
        glFinish();
    }
    if (a->built_now && a->bench_left == 0) {
        /* The HUD would show the build as the frame time: draw once more,
         * so it shows what a frame at this depth costs. */
        a->built_now = false;
        glutPostRedisplay();
    } else {
        a->built_now = false;
        a->frame_ms = sl_now_ms() - t0;
    }
    if (a->trace) {
        /* mesh_builds counts every mesh the cache has built, so a test
         * can see that a depth visited twice was built once. */
        const sl_mesh_cache *mc = sl_renderer_meshes(a->renderer);
        unsigned builds = 0;
        for (int k = 0; k < SL_MESH_KIND_COUNT; k++)
            for (int d = 0; d <= SL_MESH_MAX_DEPTH; d++)
                builds += mc->builds[k][d];
        printf("frame %lu keys=%lu mode=%s depth=%d rotate=%g,%g polygon=%s compare=%d "
               "size=%dx%d mesh_builds=%u\n",
               a->frames, a->keys, sl_mode_name(a->lab.s.mode), a->lab.s.depth,
               (double)a->lab.s.rot_x, (double)a->lab.s.rot_y, a->lab.s.line ? "line" : "fill",
               a->lab.ov.compare ? 1 : 0, a->width, a->height, builds);
        fflush(stdout);
    }
    if (a->bench_left > 0) {
        /* The first frame builds the mesh: timing starts after it. */
        if (a->frames == 1)
            a->bench_t0 = sl_now_ms();
        if (--a->bench_left == 0) {
            double s = (sl_now_ms() - a->bench_t0) / 1000.0;
            int timed = a->bench_total - 1;
            printf("frames=%d\nseconds=%.3f\nfps=%.1f\nframe_ms=%.3f\n", timed, s,
                   timed / s, 1000.0 * s / timed);
            fflush(stdout);
            glutLeaveMainLoop();
        } else {
            glutPostRedisplay();
        }
    }
}

/* --- Update ---------------------------------------------------------- */

/* Saves the picture, without the HUD, as the first free lab-NNNN.png in
 * the working directory.  O_EXCL reserves the name, so an existing file
 * (another lab's, or an earlier run's) is never overwritten. */
static void save_screenshot(lab_app *a)
{
    char err[512], path[32];
    sl_image img = {0};
    if (!draw_picture(a))
        return;
    /* The back buffer holds the picture just drawn; the front one still
     * shows the previous frame with its HUD until the next swap. */
    glReadBuffer(GL_BACK);
    if (!sl_read_rgb(0, 0, a->width, a->height, &img, err, sizeof err)) {
        fprintf(stderr, "shading-lab: cannot save a screenshot: %s\n", err);
        a->message = "screenshot failed: see the terminal";
        return;
    }
    int fd = -1;
    for (int i = 1; i <= LAB_MAX_SHOTS && fd < 0; i++) {
        snprintf(path, sizeof path, "lab-%04d.png", i);
        fd = open(path, O_WRONLY | O_CREAT | O_EXCL, 0644);
        if (fd < 0 && errno != EEXIST)
            break;
    }
    if (fd < 0) {
        fprintf(stderr, "shading-lab: cannot save a screenshot: no free name lab-NNNN.png in "
                        "the working directory (%s)\n",
                strerror(errno));
        a->message = "screenshot failed: see the terminal";
        sl_image_free(&img);
        return;
    }
    close(fd);
    if (!sl_png_write(path, &img, err, sizeof err)) {
        unlink(path);
        fprintf(stderr, "shading-lab: %s\n", err);
        a->message = "screenshot failed: see the terminal";
    } else {
        printf("saved %s\n", path);
        fflush(stdout);
        a->message = "screenshot saved (path in the terminal)";
    }
    sl_image_free(&img);
}

static void quit(lab_app *a)
{
    /* The window's context is current in a callback: free the GL objects
     * now, while it exists. */
    sl_renderer_destroy(a->renderer, true);
    a->renderer = NULL;
    glutLeaveMainLoop();
}

static void handle_key(int key)
{
    lab_app *a = app_of_window();
    if (!a || !a->renderer)
        return;
    sl_action act = sl_lab_key(&a->lab, key);
    a->keys++;
    a->message = act.message;
    if (a->trace) {
        printf("key %d flags=%u%s%s\n", key, act.flags, act.message ? " message=" : "",
               act.message ? act.message : "");
        fflush(stdout);
    }
    if (act.flags & SL_ACT_SAVE)
        save_screenshot(a);
    if (act.flags & SL_ACT_QUIT) {
        quit(a);
        return;
    }
    set_title(a);
    /* Saving drew into the back buffer; redraw so the HUD comes back.
     * Keys that change nothing still redraw, so the HUD's message and the
     * trace's key count stay current. */
    glutPostRedisplay();
}

static void on_keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    handle_key(key);
}

static void on_special(int key, int x, int y)
{
    (void)x;
    (void)y;
    /* Shift+arrows move the light (lab.h); plain arrows turn the model. */
    bool shift = (glutGetModifiers() & GLUT_ACTIVE_SHIFT) != 0;
    switch (key) {
    case GLUT_KEY_LEFT: handle_key(shift ? SL_KEY_SHIFT_LEFT : SL_KEY_LEFT); break;
    case GLUT_KEY_RIGHT: handle_key(shift ? SL_KEY_SHIFT_RIGHT : SL_KEY_RIGHT); break;
    case GLUT_KEY_UP: handle_key(shift ? SL_KEY_SHIFT_UP : SL_KEY_UP); break;
    case GLUT_KEY_DOWN: handle_key(shift ? SL_KEY_SHIFT_DOWN : SL_KEY_DOWN); break;
    default: break; /* the lab has no other special keys */
    }
}

static void on_reshape(int w, int h)
{
    lab_app *a = app_of_window();
    if (!a)
        return;
    /* A window may be 0 pixels high for a moment while it is resized:
     * render.c's projection and the compare grid take 0 as 1, and
     * glViewport accepts 0. */
    a->width = w > 0 ? w : 0;
    a->height = h > 0 ? h : 0;
    glutPostRedisplay();
}

/* The window manager's close button: the context still exists here. */
static void on_close(void)
{
    lab_app *a = app_of_window();
    if (a && a->renderer) {
        sl_renderer_destroy(a->renderer, true);
        a->renderer = NULL;
    }
}

/* --- Init / De-init -------------------------------------------------- */

int main(int argc, char **argv)
{
    char err[512];
    sl_cli cli;
    if (!sl_cli_parse(argc, argv, SL_FRONT_LAB, &cli, err, sizeof err)) {
        fprintf(stderr, "shading-lab: %s\n", err);
        return 2;
    }
    if (cli.help) {
        sl_cli_usage(stdout, SL_FRONT_LAB);
        return 0;
    }
    if (cli.version) {
        printf("shading-lab %s\n", SHADING_VERSION);
        return 0;
    }
    const char *display = getenv("DISPLAY");
    if (!display || !*display) {
        fprintf(stderr, "shading-lab: no display (DISPLAY is unset): expected an X display; "
                        "shading-render draws the same pictures into PNGs without one\n");
        return 1;
    }

    static lab_app app; /* static for its size, reached only through window data */
    memset(&app, 0, sizeof app);
    app.lab = cli.lab;
    app.width = cli.width;
    app.height = cli.height;
    app.trace = cli.trace;
    app.depth_auto = cli.depth_auto;
    snprintf(app.depth_reason, sizeof app.depth_reason, "%s", cli.depth_reason);
    app.bench_left = app.bench_total = cli.bench_frames;
    app.renderer = sl_renderer_create();
    if (!app.renderer) {
        fprintf(stderr, "shading-lab: out of memory\n");
        return 1;
    }

    /* Our flags are parsed already; GLUT gets only the program name, so it
     * cannot take a flag of ours for one of its own. */
    int gargc = 1;
    char *gargv[] = {argv[0], NULL};
    glutInit(&gargc, gargv);
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
    /* GLUT_STENCIL for the depth buffer's sake: GLX sorts configs by
     * larger depth first, so GLUT_DEPTH alone gets llvmpipe's 32-bit depth,
     * while with a stencil it is 24 bits as in the headless context.  Line
     * mode draws each shared edge twice at equal depths, and which copy wins
     * depends on the depth buffer's precision: with 32 bits the window and
     * shading-render disagreed on 24 pixels of flat line mode. */
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(cli.width, cli.height);
    app.window = glutCreateWindow("shading-lab");
    glutSetWindowData(&app);
    set_title(&app);
    glutDisplayFunc(on_display);
    glutReshapeFunc(on_reshape);
    glutKeyboardFunc(on_keyboard);
    glutSpecialFunc(on_special);
    glutCloseFunc(on_close);
    if (app.trace) {
        GLint depth_bits = 0, stencil_bits = 0;
        glGetIntegerv(GL_DEPTH_BITS, &depth_bits);
        glGetIntegerv(GL_STENCIL_BITS, &stencil_bits);
        printf("window %dx%d renderer=%s depth_bits=%d stencil_bits=%d\n", cli.width,
               cli.height, (const char *)glGetString(GL_RENDERER), (int)depth_bits,
               (int)stencil_bits);
        fflush(stdout);
    }

    glutMainLoop();

    /* --- De-init --- */
    /* glutMainLoop has destroyed the window and freed freeglut's state on
     * its way out (GLUT_ACTION_GLUTMAINLOOP_RETURNS); on_close freed the
     * renderer's GL objects while the context still existed. */
    sl_renderer_destroy(app.renderer, false);
    return app.status;
}
