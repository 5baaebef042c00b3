/* test_glcalls.c - the GL-call text of the panel and the export: the
 * lecture's spelling, the current values, shortest exact numbers, and
 * calls present exactly when the state needs them. */
#include "sl_test.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/codegen/glcalls.h"
#include "core/lab/lab.h"
#include "core/scene/scene.h"
#include "core/codegen/export_c.h"

static char *panel_for(const char *preset, bool faceted, int w, int h)
{
    static sl_scene s;
    assert_true(sl_scene_preset(preset, &s));
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = &s;
    f.faceted = faceted;
    f.rot_x = 20.0f;
    f.rot_y = 30.0f;
    char *t = sl_glcalls_panel(&f, w, h);
    assert_non_null(t);
    return t;
}

static void has(const char *text, const char *needle)
{
    if (!strstr(text, needle))
        fail_msg("expected '%s' in:\n%s", needle, text);
}

static void lacks(const char *text, const char *needle)
{
    if (strstr(text, needle))
        fail_msg("did not expect '%s' in:\n%s", needle, text);
}

/* a comes before b in the text. */
static void before(const char *text, const char *a, const char *b)
{
    const char *pa = strstr(text, a), *pb = strstr(text, b);
    assert_non_null(pa);
    assert_non_null(pb);
    if (pa > pb)
        fail_msg("expected '%s' before '%s'", a, b);
}

static void floats_are_shortest_and_exact(void **state)
{
    (void)state;
    char b[32];
    assert_string_equal(sl_glcalls_float(0.2f, b), "0.2");
    assert_string_equal(sl_glcalls_float(1.0f, b), "1.0");
    assert_string_equal(sl_glcalls_float(-1.5f, b), "-1.5");
    assert_string_equal(sl_glcalls_float(0.0f, b), "0.0");
    assert_string_equal(sl_glcalls_float(128.0f, b), "128.0");
    assert_string_equal(sl_glcalls_float(1e-5f, b), "1e-05");
    assert_string_equal(sl_glcalls_float(27.897436f, b), "27.897436");
    /* Every float read back as a C literal (double, then float) is the
     * same float, over many magnitudes. */
    unsigned x = 12345u;
    for (int i = 0; i < 20000; i++) {
        x = x * 1103515245u + 12345u;
        float v = (float)((double)(x >> 8) / 16777216.0 * pow(10.0, (double)(i % 13) - 6.0));
        if (i & 1)
            v = -v;
        sl_glcalls_float(v, b);
        if ((float)strtod(b, NULL) != v)
            fail_msg("%.9g printed as %s", (double)v, b);
        assert_non_null(strpbrk(b, ".e"));
    }
}

/* Slides 66-67 as the lecture writes them, with the lab's values. */
static void lecture_panel_reads_like_the_slides(void **state)
{
    (void)state;
    char *t = panel_for("lecture", true, 512, 512);
    has(t, "GLfloat light0_ambient[] = {0.2, 0.2, 0.2, 1.0};\n");
    has(t, "GLfloat light0_diffuse[] = {1.0, 1.0, 1.0, 1.0};\n");
    has(t, "GLfloat light0_specular[] = {0.0, 0.0, 0.0, 1.0};\n");
    has(t, "GLfloat light0_position[] = {0.0, 0.0, 1.0, 0.0};\n");
    has(t, "glLightfv(GL_LIGHT0, GL_AMBIENT, light0_ambient);\n");
    has(t, "glLightfv(GL_LIGHT0, GL_POSITION, light0_position);\n");
    has(t, "glEnable(GL_LIGHT0);\n");
    has(t, "GLfloat mat_diffuse[] = {0.8, 0.6, 0.4, 1.0};\n");
    has(t, "glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, mat_diffuse);\n");
    has(t, "glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0);\n");
    has(t, "glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);\n");
    has(t, "glEnable(GL_LIGHTING);\n");
    has(t, "glShadeModel(GL_FLAT);\n");
    has(t, "glOrtho(-1.5, 1.5, -1.5, 1.5, 1.0, 20.0);\n");
    has(t, "glRotatef(20.0, 1.0, 0.0, 0.0);\n");
    has(t, "glRotatef(30.0, 0.0, 1.0, 0.0);\n");
    has(t, "20 triangles, face normals");
    /* Defaults a fresh context already has are not set again. */
    lacks(t, "GL_SPOT_CUTOFF");
    lacks(t, "ATTENUATION");
    lacks(t, "LOCAL_VIEWER");
    lacks(t, "GL_LIGHT1");
    lacks(t, "glScalef");
    /* The lecture's light is in the world frame: placed after the camera,
     * before the model's rotation; the camera at home writes 0, not -0. */
    has(t, "glLoadIdentity();\nglTranslatef(0.0, 0.0, -6.0);\nglRotatef(0.0, 1.0, 0.0, 0.0);\n"
           "glRotatef(0.0, 0.0, -1.0, 0.0);\nGLfloat light0_position[]");
    before(t, "glLightfv(GL_LIGHT0, GL_POSITION", "glRotatef(20.0");
    lacks(t, "-0.0");
    /* The position is not set with the colours, before the camera. */
    before(t, "glTranslatef", "light0_position");
    free(t);
}

/* Position of `needle` in `text`, failing when absent. */
static size_t at(const char *text, const char *needle)
{
    const char *p = strstr(text, needle);
    if (!p)
        fail_msg("expected '%s' in:\n%s", needle, text);
    return (size_t)(p - text);
}

/* Slides 3 and 20 with camera.h's list: each light's GL_POSITION and
 * GL_SPOT_DIRECTION stand where its frame's matrix is in force, in the
 * modelview, after the state. */
static void lights_are_placed_in_their_frames(void **state)
{
    (void)state;
    static sl_scene s;
    assert_true(sl_scene_preset("two-lights", &s));
    s.lights[2] = s.lights[1];
    s.lights[2].enabled = true;
    s.lights[0].frame = SL_LIGHT_FRAME_MODEL;
    s.lights[1].frame = SL_LIGHT_FRAME_EYE;
    s.lights[2].frame = SL_LIGHT_FRAME_WORLD;
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = &s;
    f.rot_x = 20.0f;
    f.rot_y = 30.0f;
    f.camera.yaw = 30.0f;
    f.camera.pitch = 340.0f;
    char *t = sl_glcalls_panel(&f, 512, 512);
    assert_non_null(t);
    size_t clear = at(t, "glClear("), ident = at(t, "glLoadIdentity();\nGLfloat light1_position");
    size_t push = at(t, "glTranslatef(0.0, 0.0, -6.0);\n");
    size_t pitch = at(t, "glRotatef(340.0, 1.0, 0.0, 0.0);\n");
    /* The yaw about -y: the number the panel edits is the yaw itself. */
    size_t yaw = at(t, "glRotatef(30.0, 0.0, -1.0, 0.0);\n");
    size_t rx = at(t, "glRotatef(20.0, 1.0, 0.0, 0.0);\n");
    size_t ry = at(t, "glRotatef(30.0, 0.0, 1.0, 0.0);\n");
    size_t eye = at(t, "glLightfv(GL_LIGHT1, GL_POSITION, light1_position);\n");
    size_t world = at(t, "glLightfv(GL_LIGHT2, GL_POSITION, light2_position);\n");
    size_t model = at(t, "glLightfv(GL_LIGHT0, GL_POSITION, light0_position);\n");
    assert_true(clear < ident && ident < eye && eye < push && push < pitch && pitch < yaw);
    assert_true(yaw < world && world < rx && rx < ry && ry < model);
    /* The colours stay with the state, once, before the clear. */
    assert_true(at(t, "glLightfv(GL_LIGHT0, GL_DIFFUSE") < clear);
    assert_true(at(t, "glEnable(GL_LIGHTING)") < clear);
    /* One GL_POSITION per light, no more. */
    int n = 0;
    for (const char *p = t; (p = strstr(p, "GL_POSITION")) != NULL; p++)
        n++;
    assert_int_equal(n, 3);
    free(t);
}

/* A spot's direction is transformed like its position: outside the eye
 * frame GL's initial (0,0,-1) would point the wrong way, so it is set
 * even at that value; without a spot, or in the eye frame, it is not. */
static void spot_direction_is_placed_with_the_light(void **state)
{
    (void)state;
    static sl_scene s;
    assert_true(sl_scene_preset("lecture", &s));
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = &s;
    f.rot_x = 20.0f;
    char *t = sl_glcalls_panel(&f, 512, 512);
    lacks(t, "GL_SPOT_DIRECTION");
    free(t);
    s.lights[0].spot_cutoff = 30.0f;
    t = sl_glcalls_panel(&f, 512, 512);
    has(t, "GLfloat light0_spot_direction[] = {0.0, 0.0, -1.0};\n");
    before(t, "glTranslatef", "glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION");
    before(t, "glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION", "glRotatef(20.0, 1.0");
    free(t);
    s.lights[0].frame = SL_LIGHT_FRAME_EYE;
    t = sl_glcalls_panel(&f, 512, 512);
    lacks(t, "GL_SPOT_DIRECTION");
    before(t, "glLightfv(GL_LIGHT0, GL_POSITION", "glTranslatef");
    free(t);
}

/* The cut-open sphere: the plane is set in the model's coordinates,
 * after the model-frame lights and before glScalef, as render.c sets it. */
static void clip_plane_before_the_scale(void **state)
{
    (void)state;
    static sl_scene s;
    assert_true(sl_scene_preset("norm-uniform-rescale", &s));
    s.clip = true;
    s.lights[0].frame = SL_LIGHT_FRAME_MODEL;
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = &s;
    f.rot_y = 30.0f;
    char *t = sl_glcalls_panel(&f, 512, 512);
    has(t, "GLdouble cut[] = {0.0, 0.0, -1.0, 0.0};");
    has(t, "glClipPlane(GL_CLIP_PLANE0, cut);\nglEnable(GL_CLIP_PLANE0);\nglScalef(0.5, 0.5, 0.5);\n");
    before(t, "glRotatef(30.0, 0.0, 1.0, 0.0)", "glLightfv(GL_LIGHT0, GL_POSITION");
    before(t, "glLightfv(GL_LIGHT0, GL_POSITION", "glClipPlane");
    free(t);
    s.clip = false;
    t = sl_glcalls_panel(&f, 512, 512);
    lacks(t, "glClipPlane");
    free(t);
}

/* The perspective camera: glFrustum with sl_camera_projection's numbers,
 * +-1.5 / 6 at the near plane, widened along the longer side. */
static void perspective_is_the_cameras_frustum(void **state)
{
    (void)state;
    static sl_scene s;
    assert_true(sl_scene_preset("lecture", &s));
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = &s;
    f.camera.projection = SL_PROJ_PERSPECTIVE;
    char *t = sl_glcalls_panel(&f, 512, 512);
    has(t, "glMatrixMode(GL_PROJECTION);\nglLoadIdentity();\n"
           "glFrustum(-0.25, 0.25, -0.25, 0.25, 1.0, 20.0);\nglMatrixMode(GL_MODELVIEW);\n");
    lacks(t, "glOrtho");
    free(t);
    t = sl_glcalls_panel(&f, 200, 400);
    has(t, "GLdouble a = 200.0 / 400.0; /* the viewport's w / h */\n");
    has(t, "glFrustum(-0.25, 0.25, -0.25 / a, 0.25 / a, 1.0, 20.0);\n");
    free(t);
    /* Evaluated as C evaluates it, the text gives camera.c's doubles, bit
     * for bit, whatever the aspect. */
    const int sizes[][2] = {{320, 200}, {724, 960}, {1001, 999}};
    for (int k = 0; k < 3; k++) {
        int w = sizes[k][0], h = sizes[k][1];
        for (int proj = 0; proj < 2; proj++) {
            f.camera.projection = proj ? SL_PROJ_PERSPECTIVE : SL_PROJ_ORTHO;
            double o[6];
            sl_camera_projection(&f.camera, w, h, o);
            t = sl_glcalls_panel(&f, w, h);
            int aw, ah;
            const char *pa = strstr(t, "GLdouble a = ");
            assert_non_null(pa);
            assert_int_equal(sscanf(pa, "GLdouble a = %d.0 / %d.0;", &aw, &ah), 2);
            assert_true(aw == w && ah == h);
            const double a = (double)aw / (double)ah;
            const char *p = strstr(t, proj ? "glFrustum(" : "glOrtho(");
            assert_non_null(p);
            double half[4], nf[2];
            const char *fmt = w > h ? "(-%lf * a, %lf * a, -%lf, %lf, %lf, %lf);"
                                    : "(-%lf, %lf, -%lf / a, %lf / a, %lf, %lf);";
            assert_int_equal(sscanf(strchr(p, '('), fmt, &half[0], &half[1], &half[2], &half[3],
                                    &nf[0], &nf[1]),
                             6);
            double got[6] = {-half[0], half[1], -half[2], half[3], nf[0], nf[1]};
            if (w > h) {
                got[0] = -half[0] * a;
                got[1] = half[1] * a;
            } else {
                got[2] = -half[2] / a;
                got[3] = half[3] / a;
            }
            for (int i = 0; i < 6; i++)
                if (got[i] != o[i])
                    fail_msg("%dx%d %s argument %d is %.17g, camera.c's %.17g", w, h,
                             proj ? "glFrustum" : "glOrtho", i, got[i], o[i]);
            free(t);
        }
    }
}

static void smooth_mode_and_wide_projection(void **state)
{
    (void)state;
    char *t = panel_for("lecture", false, 320, 200);
    has(t, "glShadeModel(GL_SMOOTH);\n");
    has(t, "glViewport(0, 0, 320, 200);\n");
    /* 1.5 * (320/200) in double is 2.4000000000000004: the panel writes
     * the expression that gives GL that value. */
    has(t, "GLdouble a = 320.0 / 200.0; /* the viewport's w / h */\nglMatrixMode(GL_PROJECTION);\n");
    has(t, "glOrtho(-1.5 * a, 1.5 * a, -1.5, 1.5, 1.0, 20.0);\n");
    free(t);
    t = panel_for("lecture", false, 200, 400);
    has(t, "glOrtho(-1.5, 1.5, -1.5 / a, 1.5 / a, 1.0, 20.0);\n");
    free(t);
}

static void spotlight_calls_carry_its_values(void **state)
{
    (void)state;
    char *t = panel_for("spot", false, 512, 512);
    has(t, "GLfloat light0_position[] = {1.5, 1.5, 2.0, 1.0};\n");
    has(t, "GLfloat light0_spot_direction[] = {-1.5, -1.5, -2.0};\n");
    has(t, "glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, light0_spot_direction);\n");
    has(t, "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0);\n");
    has(t, "glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0);\n");
    free(t);
}

static void attenuation_calls_carry_its_values(void **state)
{
    (void)state;
    char *t = panel_for("attenuation", false, 512, 512);
    lacks(t, "GL_CONSTANT_ATTENUATION"); /* 1 is GL's own */
    has(t, "glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.5);\n");
    has(t, "glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.25);\n");
    free(t);
}

static void two_lights_both_and_only_them(void **state)
{
    (void)state;
    char *t = panel_for("two-lights", false, 512, 512);
    has(t, "glEnable(GL_LIGHT0);\n");
    has(t, "glEnable(GL_LIGHT1);\n");
    has(t, "GLfloat light1_diffuse[] = {1.0, 0.3, 0.2, 1.0};\n");
    lacks(t, "GL_LIGHT2");
    free(t);
}

/* Slide 28's order: enabling copies the current colour at once. */
static void color_material_in_slide_28_order(void **state)
{
    (void)state;
    char *t = panel_for("color-material", false, 512, 512);
    has(t, "glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);\n");
    has(t, "GLfloat color[] = {0.0, 0.0, 0.8, 1.0};\n");
    before(t, "glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE", "glColorMaterial");
    before(t, "glColorMaterial", "glEnable(GL_COLOR_MATERIAL)");
    before(t, "glEnable(GL_COLOR_MATERIAL)", "glColor4fv(color)");
    free(t);
}

static void fan_has_no_lighting(void **state)
{
    (void)state;
    char *t = panel_for("fan", true, 512, 512);
    lacks(t, "glLightfv");
    lacks(t, "glEnable(GL_LIGHTING)");
    has(t, "GL_TRIANGLE_FAN");
    has(t, "glShadeModel(GL_FLAT);\n");
    free(t);
}

/* A scene's fixed shade model wins over the mode's. */
static void scene_shade_overrides_the_mode(void **state)
{
    (void)state;
    char *t = panel_for("fan-smooth", true, 512, 512);
    has(t, "glShadeModel(GL_SMOOTH);\n");
    free(t);
    t = panel_for("sphere-normals-flat", false, 512, 512);
    has(t, "glShadeModel(GL_FLAT);\n");
    has(t, "sphere normals");
    free(t);
}

static void normalization_lesson_calls(void **state)
{
    (void)state;
    char *t = panel_for("norm-uniform-rescale", false, 512, 512);
    has(t, "glEnable(GL_RESCALE_NORMAL);\n");
    has(t, "glScalef(0.5, 0.5, 0.5);\n");
    lacks(t, "GL_NORMALIZE");
    free(t);
    t = panel_for("norm-nonuniform-normalize", false, 512, 512);
    has(t, "glEnable(GL_NORMALIZE);\n");
    has(t, "glScalef(1.0, 0.5, 1.0);\n");
    free(t);
    t = panel_for("norm-uniform-off", false, 512, 512);
    lacks(t, "GL_NORMALIZE");
    lacks(t, "GL_RESCALE_NORMAL");
    free(t);
}

/* The panel is made from the state each time, so a value changed (as a
 * key changes it) is the value shown. */
/* A frame of the preset, all else zero, drawing the scene s holds. */
static sl_frame frame_of(const char *preset, sl_scene *s)
{
    assert_true(sl_scene_preset(preset, s));
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = s;
    return f;
}

static void panel_follows_the_state(void **state)
{
    (void)state;
    sl_scene s;
    sl_frame f = frame_of("lecture", &s);
    s.lights[0].diffuse[0] = 0.7f;
    s.material.shininess = 64.0f;
    s.local_viewer = true;
    f.line = true;
    char *t = sl_glcalls_panel(&f, 512, 512);
    has(t, "GLfloat light0_diffuse[] = {0.7, 1.0, 1.0, 1.0};\n");
    has(t, "glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 64.0);\n");
    has(t, "glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);\n");
    has(t, "glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);\n");
    free(t);
}

/* The clear is the list's: a geometry frame clears colour and depth, a
 * per-pixel view (pixels put with the depth test off) colour alone. */
static void clear_names_the_buffers_the_frame_uses(void **state)
{
    (void)state;
    sl_scene s;
    sl_frame f = frame_of("lecture", &s);
    static const struct {
        sl_frame_view view;
        const char *clear;
    } want[] = {
        {SL_VIEW_GEOMETRY, "glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);\n"},
        {SL_VIEW_REFERENCE, "glClear(GL_COLOR_BUFFER_BIT);\n"},
        {SL_VIEW_ERROR, "glClear(GL_COLOR_BUFFER_BIT);\n"},
    };
    for (size_t i = 0; i < sizeof want / sizeof want[0]; i++) {
        f.view = want[i].view;
        char *t = sl_glcalls_panel(&f, 512, 512);
        assert_non_null(t);
        has(t, want[i].clear);
        free(t);
    }
}

static void export_has_the_lecture_structure(void **state)
{
    (void)state;
    sl_scene s;
    assert_true(sl_scene_preset("spot", &s));
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = &s;
    f.depth = 3;
    char *t = sl_export_c(&f, 256, 128, "shading-render --scene spot");
    assert_non_null(t);
    has(t, "#define X .525731112119133606\n");
    has(t, "{9,4,5}");
    lacks(t, "{4,9,5},");
    has(t, "static int depth = 3;");
    has(t, "#define WIDTH 256\n#define HEIGHT 128\n");
    has(t, "    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0);\n");
    has(t, "subdivide(v12, v23, v31, depth - 1);");
    has(t, "#ifdef SHADING_EXPORT_HEADLESS");
    has(t, "OSMesaCreateContextExt");
    has(t, "glutCreateWindow");
    has(t, "P6");
    lacks(t, "fan(void)");
    /* Lights are placed in display(), in the modelview, not in init(). */
    before(t, "static void display(void)", "glLightfv(GL_LIGHT0, GL_POSITION");
    before(t, "static void display(void)", "glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION");
    before(t, "glLightf(GL_LIGHT0, GL_SPOT_CUTOFF", "static void display(void)");
    free(t);
}

/* One material for both faces is GL_FRONT_AND_BACK; a back of its own
 * is GL_FRONT's calls and then GL_BACK's with its own arrays, in the
 * panel and in the export alike, and the back's numbers are shown, not
 * edited (the live panel's numbers are the front's). */
static void back_material_writes_front_and_back(void **state)
{
    (void)state;
    static sl_scene s;
    assert_true(sl_scene_preset("highlight", &s));
    s.clip = s.two_side = true;
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = &s;
    char *t = sl_glcalls_panel(&f, 256, 256);
    has(t, "glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, mat_diffuse);");
    lacks(t, "GL_BACK,");
    free(t);
    s.back_own = true;
    s.back = s.material;
    s.back.diffuse[0] = 0.125f;
    s.back.shininess = 7.0f;
    t = sl_glcalls_panel(&f, 256, 256);
    lacks(t, "GL_FRONT_AND_BACK, GL_");
    has(t, "glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);");
    has(t, "GLfloat mat_back_diffuse[] = {0.125, ");
    has(t, "glMaterialfv(GL_BACK, GL_DIFFUSE, mat_back_diffuse);");
    has(t, "glMaterialf(GL_BACK, GL_SHININESS, 7.0);");
    before(t, "glMaterialf(GL_FRONT, GL_SHININESS", "GLfloat mat_back_ambient[]");
    before(t, "glMaterialf(GL_BACK, GL_SHININESS", "glEnable(GL_LIGHTING);");
    free(t);
    sl_glcalls_spans sp = {0};
    t = sl_glcalls_panel_live(&f, 256, 256, false, &sp);
    assert_non_null(t);
    const char *back = strstr(t, "mat_back_ambient[]");
    assert_non_null(back);
    size_t from = (size_t)(back - t), to = (size_t)(strstr(t, "glEnable(GL_LIGHTING)") - t);
    for (size_t i = 0; i < sp.n; i++)
        if (sp.v[i].start > from && sp.v[i].start < to)
            fail_msg("the back material's number at %zu is editable as kind %d", sp.v[i].start,
                     sp.v[i].field.kind);
    free(sp.v);
    free(t);
    t = sl_export_c(&f, 256, 256, "test");
    assert_non_null(t);
    has(t, "glMaterialfv(GL_BACK, GL_DIFFUSE, mat_back_diffuse);");
    has(t, "glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);");
    free(t);
}

/* The export's camera: its angles are variables the keys change, written
 * into the modelview by name, and its projection is computed in reshape
 * from the window's aspect. */
static void export_has_the_camera(void **state)
{
    (void)state;
    sl_scene s;
    assert_true(sl_scene_preset("lecture", &s));
    s.lights[0].frame = SL_LIGHT_FRAME_MODEL;
    sl_frame f;
    memset(&f, 0, sizeof f);
    f.scene = &s;
    f.camera.projection = SL_PROJ_PERSPECTIVE;
    f.camera.yaw = 30.0f;
    f.camera.pitch = 340.0f;
    f.rot_x = 10.0f;
    char *t = sl_export_c(&f, 512, 512, "test");
    assert_non_null(t);
    has(t, "static GLfloat yaw = 30.0, pitch = 340.0;");
    has(t, "static GLfloat rot_x = 10.0, rot_y = 0.0;");
    has(t, "        glFrustum(-0.25 * a, 0.25 * a, -0.25, 0.25, 1.0, 20.0);\n");
    has(t, "        glFrustum(-0.25, 0.25, -0.25 / a, 0.25 / a, 1.0, 20.0);\n");
    lacks(t, "glOrtho");
    has(t, "    glLoadIdentity();\n    glTranslatef(0.0, 0.0, -6.0);\n"
           "    glRotatef(pitch, 1.0, 0.0, 0.0);\n    glRotatef(yaw, 0.0, -1.0, 0.0);\n"
           "    glRotatef(rot_x, 1.0, 0.0, 0.0);\n    glRotatef(rot_y, 0.0, 1.0, 0.0);\n"
           "    GLfloat light0_position[]");
    free(t);
    f.camera.projection = SL_PROJ_ORTHO;
    t = sl_export_c(&f, 512, 512, "test");
    has(t, "        glOrtho(-1.5 * a, 1.5 * a, -1.5, 1.5, 1.0, 20.0);\n");
    lacks(t, "glFrustum");
    free(t);
}

static const struct CMUnitTest glcalls_tests[] = {
    cmocka_unit_test(floats_are_shortest_and_exact),
    cmocka_unit_test(lecture_panel_reads_like_the_slides),
    cmocka_unit_test(smooth_mode_and_wide_projection),
    cmocka_unit_test(lights_are_placed_in_their_frames),
    cmocka_unit_test(spot_direction_is_placed_with_the_light),
    cmocka_unit_test(clip_plane_before_the_scale),
    cmocka_unit_test(perspective_is_the_cameras_frustum),
    cmocka_unit_test(spotlight_calls_carry_its_values),
    cmocka_unit_test(attenuation_calls_carry_its_values),
    cmocka_unit_test(two_lights_both_and_only_them),
    cmocka_unit_test(color_material_in_slide_28_order),
    cmocka_unit_test(fan_has_no_lighting),
    cmocka_unit_test(scene_shade_overrides_the_mode),
    cmocka_unit_test(normalization_lesson_calls),
    cmocka_unit_test(panel_follows_the_state),
    cmocka_unit_test(clear_names_the_buffers_the_frame_uses),
    cmocka_unit_test(export_has_the_lecture_structure),
    cmocka_unit_test(export_has_the_camera),
    cmocka_unit_test(back_material_writes_front_and_back),
};

SL_TEST_MAIN(glcalls_tests)
