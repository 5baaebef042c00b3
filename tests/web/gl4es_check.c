/*
 * gl4es_check.c - the gl4es bugs of patches/gl4es/, each drawn in
 * WebGL and read back (scripts/web.sh --check-gl4es; ctest label web).
 *
 * One check per patch, each failing without it: a spot light's cutoff, its
 * unnormalised direction, glDrawPixels drawing black, GL_UNPACK_SKIP_ROWS,
 * INVALID_OPERATION from texture 0 after glDrawPixels, glWindowPos
 * with a viewport that does not start at the window's corner, the
 * pixel store state (GL_UNPACK_ROW_LENGTH) left as it was by glDrawPixels,
 * GL_RESCALE_NORMAL rescaling the normal instead of normalizing it, and
 * client arrays (an indexed draw reading past its index count, and an
 * array of over 2 MB), and glPolygonMode(GL_LINE) from buffer objects and
 * of more than 65536 vertices.
 * Expected colours are the GL 1.x lighting equation (GL 2.1 spec, 2.14.1)
 * in double; tolerance 3 levels (8-bit rounding plus WebGL's float).
 * Then gl4es's lighting shader itself, vertex by vertex (directional,
 * positional with attenuation and the local viewer, spot), held to the
 * equation within 8-bit rounding: where the page's smooth pictures differ
 * from Mesa's, the lighting is not the cause.
 * Prints "ok NAME" or "FAIL NAME: why" per check; exit 0 when all pass.
 */
#define GL_GLEXT_PROTOTYPES 1 /* glWindowPos2i */
#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "platform/web_gl.h"

enum { SIZE = 64, GRID = 8 };

static int failures;

static void report(const char *name, int ok, const char *why)
{
    printf(ok ? "ok %s\n" : "FAIL %s: %s\n", name, why);
    failures += !ok;
}

static void pixel(int x, int y, unsigned char rgb[3])
{
    unsigned char px[4];
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    rgb[0] = px[0];
    rgb[1] = px[1];
    rgb[2] = px[2];
}

/* Whether the line checks' triangle has its bottom edge drawn: y = -0.5
 * runs along the centres of row 16, so one of rows 15-17 is white. */
static int bottom_edge_lit(void)
{
    int lit = 0;
    unsigned char c[3];
    for (int y = 15; y <= 17; y++) {
        pixel(SIZE / 2, y, c);
        lit |= c[0] == 255 && c[1] == 255 && c[2] == 255;
    }
    return lit;
}

/* The square [-1, 1]^2 at z = 0, facing +z, as a GRID x GRID mesh so that
 * vertices sit at multiples of 2 / GRID (Gouraud: exact at a vertex). */
static void lit_square(void)
{
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (int j = 0; j < GRID; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int i = 0; i <= GRID; i++) {
            float x = -1.0f + 2.0f * (float)i / GRID;
            glVertex3f(x, -1.0f + 2.0f * (float)j / GRID, 0.0f);
            glVertex3f(x, -1.0f + 2.0f * (float)(j + 1) / GRID, 0.0f);
        }
        glEnd();
    }
}

/* A cleared frame looking at [-1, 1]^2 down -z, shifted half a pixel so
 * that the vertices at multiples of 2 / GRID fall on pixel centres; the
 * modelview the identity. */
static void ortho_frame(void)
{
    glViewport(0, 0, SIZE, SIZE);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double h = 1.0 / SIZE;
    glOrtho(-1 - h, 1 - h, -1 - h, 1 - h, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* A white spot light at (0, 0, 1) pointing along dir, on a white diffuse
 * square; no ambient, no specular. */
static void spot_frame(const float dir[3], float cutoff, float exponent)
{
    const float black[4] = {0, 0, 0, 1}, white[4] = {1, 1, 1, 1}, pos[4] = {0, 0, 1, 1};
    ortho_frame();
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
    glLightfv(GL_LIGHT0, GL_AMBIENT, black);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, black);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, black);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, white);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, black);
    lit_square();
    glDisable(GL_LIGHTING);
}

/* The window pixel at a vertex (vx, vy) of the square. */
static void vertex_pixel(double vx, double vy, unsigned char rgb[3])
{
    pixel((int)lround((vx + 1.0) * 0.5 * SIZE), (int)lround((vy + 1.0) * 0.5 * SIZE), rgb);
}

/* The diffuse level at (vx, vy, 0) for the light at (0, 0, 1) with a unit
 * spot direction (0, 0, -1): n.l times (cos angle)^exponent, 0 outside
 * the cutoff. */
static double expected_level(double vx, double vy, double cutoff_deg, double exponent)
{
    double d = sqrt(vx * vx + vy * vy + 1.0);
    double cosang = 1.0 / d; /* -VP . s, s = (0, 0, -1) */
    double ndotl = 1.0 / d;
    double spot = cosang < cos(cutoff_deg * 3.14159265358979323846 / 180.0) ? 0.0 : pow(cosang, exponent);
    double v = ndotl * spot;
    return 255.0 * (v > 1.0 ? 1.0 : v);
}

static void check_level(const char *name, double vx, double vy, double want)
{
    unsigned char c[3];
    char why[160];
    vertex_pixel(vx, vy, c);
    int ok = fabs(c[0] - want) <= 3.0 && fabs(c[1] - want) <= 3.0 && fabs(c[2] - want) <= 3.0;
    snprintf(why, sizeof why, "at vertex (%.2f, %.2f) got (%d, %d, %d), expected %.1f +- 3",
             vx, vy, c[0], c[1], c[2], want);
    report(name, ok, why);
}

/* gl4es's lighting shader against the GL equation, one vertex at a time:
 * GL_POINTS of size 1 at pixel centres carry their vertex's colour with no
 * interpolation, so each byte is the equation's value (GL 2.1 spec,
 * 2.14.1, evaluated here in double from the same float inputs) rounded to
 * 8 bits.  Tolerance: 0.5 level of rounding plus 0.02 for the shader's
 * float arithmetic (a relative 8e-5; Mesa's llvmpipe stays within it too).
 * A light set per case: directional with a specular highlight, positional
 * with attenuation and the local viewer, and a spotlight. */
enum { LIT_POINTS = SIZE * SIZE };

struct lit_case {
    const char *name;
    float pos[4], spot_dir[3], spot_cutoff, spot_exponent, att[3];
    int local_viewer;
};

static double dot3(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void unit3(double v[3])
{
    double n = sqrt(dot3(v, v));
    for (int k = 0; k < 3; k++)
        v[k] /= n;
}

/* The equation for one light in the eye frame (the modelview is the
 * identity): scene ambient times the material's ambient, then the light's
 * ambient, diffuse and specular terms scaled by attenuation and spot. */
static void lit_expected(const struct lit_case *lc, const float n[3], double x, double y, const float mat[3][3],
                         double out[3])
{
    const double ka = 0.2f, kd = 1.0, ks = 1.0, shininess = 20.0f;
    double vp[3], att = 1.0, spot = 1.0, nn[3] = {n[0], n[1], n[2]};
    if (lc->pos[3] == 0.0f) {
        for (int k = 0; k < 3; k++)
            vp[k] = lc->pos[k];
    } else {
        vp[0] = lc->pos[0] - x, vp[1] = lc->pos[1] - y, vp[2] = lc->pos[2];
        double d = sqrt(dot3(vp, vp));
        att = 1.0 / (lc->att[0] + lc->att[1] * d + lc->att[2] * d * d);
    }
    unit3(vp);
    if (lc->spot_cutoff != 180.0f) {
        double s[3] = {lc->spot_dir[0], lc->spot_dir[1], lc->spot_dir[2]};
        unit3(s);
        double c = -dot3(vp, s);
        spot = c >= cos(lc->spot_cutoff * 3.14159265358979323846 / 180.0) ? pow(c > 0 ? c : 0, lc->spot_exponent) : 0.0;
    }
    double nl = dot3(nn, vp), h[3];
    double eye[3] = {0, 0, 1};
    if (lc->local_viewer) {
        eye[0] = -x, eye[1] = -y, eye[2] = 0.0;
        unit3(eye);
    }
    for (int k = 0; k < 3; k++)
        h[k] = vp[k] + eye[k];
    unit3(h);
    double nh = dot3(nn, h);
    double spec = nl > 0 && nh > 0 ? pow(nh, shininess) : 0.0;
    for (int k = 0; k < 3; k++) {
        double c = 0.2f * mat[0][k] + att * spot * (ka * mat[0][k] + (nl > 0 ? nl : 0) * kd * mat[1][k] + spec * ks * mat[2][k]);
        out[k] = 255.0 * (c < 0 ? 0 : c > 1 ? 1 : c);
    }
}

static void check_vertex_lighting(const struct lit_case *lc)
{
    const float mat[3][3] = {{0.8f, 0.6f, 0.4f}, {0.7f, 0.5f, 0.3f}, {0.5f, 0.5f, 0.5f}};
    const float black[4] = {0, 0, 0, 1}, la[4] = {0.2f, 0.2f, 0.2f, 1}, white[4] = {1, 1, 1, 1};
    float m4[3][4];
    for (int r = 0; r < 3; r++) {
        for (int k = 0; k < 3; k++)
            m4[r][k] = mat[r][k];
        m4[r][3] = 1;
    }
    glViewport(0, 0, SIZE, SIZE);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, SIZE, 0, SIZE, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, la);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, lc->local_viewer);
    glLightfv(GL_LIGHT0, GL_AMBIENT, la);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT0, GL_POSITION, lc->pos);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, lc->spot_dir);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, lc->spot_cutoff);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, lc->spot_exponent);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, lc->att[0]);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, lc->att[1]);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, lc->att[2]);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, m4[0]);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, m4[1]);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, m4[2]);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, black);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
    glPointSize(1.0f);
    static float normals[LIT_POINTS][3];
    /* Unit normals over the front hemisphere from a fixed LCG (the same
     * in every C library), rounded to float as glNormal3fv takes them. */
    unsigned long long st = 7;
    glBegin(GL_POINTS);
    for (int i = 0; i < LIT_POINTS; i++) {
        double r[3];
        for (int k = 0; k < 3; k++) {
            st = st * 6364136223846793005ULL + 1442695040888963407ULL;
            r[k] = (double)(st >> 11) / 9007199254740992.0;
        }
        double v[3] = {2 * r[0] - 1, 2 * r[1] - 1, r[2] + 1e-3};
        unit3(v);
        for (int k = 0; k < 3; k++)
            normals[i][k] = (float)v[k];
        glNormal3fv(normals[i]);
        glVertex2f((float)(i % SIZE) + 0.5f, (float)(i / SIZE) + 0.5f);
    }
    glEnd();
    glDisable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 0);
    static unsigned char px[LIT_POINTS * 4];
    glReadPixels(0, 0, SIZE, SIZE, GL_RGBA, GL_UNSIGNED_BYTE, px);
    double worst = 0.0;
    int worst_at = 0, worst_k = 0;
    double worst_want = 0.0;
    for (int i = 0; i < LIT_POINTS; i++) {
        double want[3];
        lit_expected(lc, normals[i], (i % SIZE) + 0.5, (i / SIZE) + 0.5, mat, want);
        for (int k = 0; k < 3; k++) {
            double d = fabs(px[4 * i + k] - want[k]);
            if (d > worst)
                worst = d, worst_at = i, worst_k = k, worst_want = want[k];
        }
    }
    char why[200];
    snprintf(why, sizeof why, "the point at (%d, %d) has %d in channel %d, the equation %.3f: off by %.3f, expected at most 0.52",
             worst_at % SIZE, worst_at / SIZE, px[4 * worst_at + worst_k], worst_k, worst_want, worst);
    report(lc->name, worst <= 0.52, why);
}

int main(void)
{
    char err[256];
    if (!sl_web_gl_open(SIZE, SIZE, err, sizeof err)) {
        printf("FAIL context: %s\n", err);
        return 1;
    }
    /* Cutoff 30 degrees: the vertex at (0.5, 0) is inside (26.6 degrees),
     * the one at (0.75, 0) outside (36.9), so it must be black. */
    const float unit[3] = {0, 0, -1}, longer[3] = {0, 0, -2};
    spot_frame(unit, 30.0f, 0.0f);
    check_level("spot_cutoff_inside", 0.5, 0.0, expected_level(0.5, 0.0, 30.0, 0.0));
    check_level("spot_cutoff_outside", 0.75, 0.0, expected_level(0.75, 0.0, 30.0, 0.0));
    /* GL_TEXTURE_2D was never enabled: no call above was invalid, so the
     * error flag must be clear after the frame. */
    glFinish();
    GLenum e = glGetError();
    char why[128];
    snprintf(why, sizeof why, "glGetError() = 0x%04x after an untextured lit frame", (unsigned)e);
    report("no_error_after_lit_frame", e == GL_NO_ERROR, why);

    /* The same light with the direction (0, 0, -2): GL uses its unit
     * vector, so the picture equals the unit direction's (exponent 2 makes
     * the spot factor 0.64 at (0.5, 0); unnormalised it would be 2.56). */
    spot_frame(longer, 90.0f, 2.0f);
    check_level("spot_direction_normalised", 0.5, 0.0, expected_level(0.5, 0.0, 90.0, 2.0));

    /* glDrawPixels of an 8x8 red block at (8, 8): red, not black. */
    glViewport(0, 0, SIZE, SIZE);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, SIZE, 0, SIZE, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    unsigned char red[8 * 8 * 3];
    for (int i = 0; i < 8 * 8; i++) {
        red[3 * i] = 255;
        red[3 * i + 1] = red[3 * i + 2] = 0;
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glRasterPos2i(8, 8);
    glDrawPixels(8, 8, GL_RGB, GL_UNSIGNED_BYTE, red);
    unsigned char c[3];
    pixel(11, 11, c);
    snprintf(why, sizeof why, "pixel (11, 11) got (%d, %d, %d), expected (255, 0, 0)", c[0], c[1],
             c[2]);
    report("drawpixels_not_black", c[0] == 255 && c[1] == 0 && c[2] == 0, why);

    /* GL_UNPACK_SKIP_ROWS 2 of a 4-row image whose rows are 10, 20, 30 and
     * 40 grey, with GL_UNPACK_SKIP_PIXELS 1 of rows 6 wide: the two rows
     * drawn are 30 and 40, bottom first. */
    unsigned char img[4 * 6 * 3];
    for (int r = 0; r < 4; r++)
        for (int k = 0; k < 6 * 3; k++)
            img[r * 18 + k] = (unsigned char)(10 * (r + 1) + (k < 3 ? 5 : 0));
    glClear(GL_COLOR_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 6);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    glRasterPos2i(20, 20);
    glDrawPixels(4, 2, GL_RGB, GL_UNSIGNED_BYTE, img);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    unsigned char lo[3], hi[3];
    pixel(20, 20, lo);
    pixel(23, 21, hi);
    snprintf(why, sizeof why, "rows got %d and %d, expected 30 and 40", lo[0], hi[0]);
    report("drawpixels_skip_rows", lo[0] == 30 && hi[0] == 40 && lo[1] == 30 && hi[2] == 40, why);

    /* glWindowPos is in window coordinates whatever the viewport: a green
     * block at window (40, 8) drawn with the viewport on the right half. */
    unsigned char green[4 * 4 * 3];
    for (int i = 0; i < 4 * 4; i++) {
        green[3 * i + 1] = 255;
        green[3 * i] = green[3 * i + 2] = 0;
    }
    glViewport(0, 0, SIZE, SIZE);
    glClear(GL_COLOR_BUFFER_BIT);
    glViewport(SIZE / 2, 0, SIZE / 2, SIZE);
    glWindowPos2i(40, 8);
    glDrawPixels(4, 4, GL_RGB, GL_UNSIGNED_BYTE, green);
    glViewport(0, 0, SIZE, SIZE);
    pixel(41, 9, c);
    snprintf(why, sizeof why, "pixel (41, 9) got (%d, %d, %d), expected (0, 255, 0)", c[0], c[1],
             c[2]);
    report("window_pos_in_window_coordinates", c[0] == 0 && c[1] == 255 && c[2] == 0, why);

    /* glDrawPixels leaves the pixel store state as it was: two parts of
     * one image, GL_UNPACK_ROW_LENGTH set once and SKIP_PIXELS/SKIP_ROWS
     * per part (as a picture drawn back without its black): a 32x24
     * block, then a column 4 wide and the image's full height at its
     * right edge.  Row r of the column is red 4 r + 2, so every row must
     * come from its own row of the image. */
    {
        enum { IW = 64, IH = 64 };
        static unsigned char pic[IW * IH * 3];
        for (int r = 0; r < IH; r++)
            for (int k = 0; k < IW; k++) {
                unsigned char *q = pic + 3 * (r * IW + k);
                q[0] = k >= 60 ? (unsigned char)(4 * r + 2) : 0;
                q[1] = k >= 60 ? 100 : 0;
                q[2] = k >= 8 && k < 40 && r >= 16 && r < 40 ? 200 : 0;
            }
        glViewport(0, 0, SIZE, SIZE);
        glClear(GL_COLOR_BUFFER_BIT);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, IW);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 8);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 16);
        glWindowPos2i(8, 16);
        glDrawPixels(32, 24, GL_RGB, GL_UNSIGNED_BYTE, pic);
        GLint row_length = -1;
        glGetIntegerv(GL_UNPACK_ROW_LENGTH, &row_length);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 60);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
        glWindowPos2i(60, 0);
        glDrawPixels(4, IH, GL_RGB, GL_UNSIGNED_BYTE, pic);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
        int bad = -1, bad_x = 0;
        unsigned char b[3] = {0, 0, 0};
        for (int r = 0; r < IH && bad < 0; r++)
            for (int k = 60; k < 64 && bad < 0; k++) {
                pixel(k, r, b);
                if (b[0] != 4 * r + 2 || b[1] != 100 || b[2] != 0) {
                    bad = r;
                    bad_x = k;
                }
            }
        pixel(20, 20, c);
        if (bad >= 0)
            snprintf(why, sizeof why,
                     "GL_UNPACK_ROW_LENGTH %d after glDrawPixels (set %d); pixel (%d, %d) "
                     "got (%d, %d, %d), expected (%d, 100, 0)",
                     (int)row_length, IW, bad_x, bad, b[0], b[1], b[2], 4 * bad + 2);
        else
            snprintf(why, sizeof why,
                     "GL_UNPACK_ROW_LENGTH %d after glDrawPixels (set %d); block pixel (20, 20) "
                     "got (%d, %d, %d), expected (0, 0, 200)",
                     (int)row_length, IW, c[0], c[1], c[2]);
        report("drawpixels_keeps_pixel_store",
               bad < 0 && row_length == IW && c[0] == 0 && c[1] == 0 && c[2] == 200, why);
    }

    /* GL_RESCALE_NORMAL rescales and does not normalize (OpenGL 2.1,
     * 2.11.3): the square's normal (0, 0, 0.5) under a modelview that
     * scales by 0.5 and moves along z.  The normal matrix doubles it to
     * (0, 0, 1); the rescale factor, 1 / |third row of the inverse| =
     * 0.5, halves it again: n.l = 0.5 under the light (0, 0, 1, 0), level
     * 127.5.  Normalizing gives 255, and a factor from elements 13-15 of
     * the inverse (the translation's y, z and w: 1 / |(0, -1, 1)|) 180. */
    {
        const float black[4] = {0, 0, 0, 1}, white[4] = {1, 1, 1, 1}, dir[4] = {0, 0, 1, 0};
        ortho_frame();
        glLightfv(GL_LIGHT0, GL_POSITION, dir);
        glTranslatef(0.0f, 0.0f, 0.5f);
        glScalef(0.5f, 0.5f, 0.5f);
        glShadeModel(GL_SMOOTH);
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_RESCALE_NORMAL);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
        glLightfv(GL_LIGHT0, GL_AMBIENT, black);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
        glLightfv(GL_LIGHT0, GL_SPECULAR, black);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, black);
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, white);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
        glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, black);
        glBegin(GL_TRIANGLE_STRIP);
        glNormal3f(0.0f, 0.0f, 0.5f);
        glVertex3f(-1.0f, -1.0f, 0.0f);
        glVertex3f(1.0f, -1.0f, 0.0f);
        glVertex3f(-1.0f, 1.0f, 0.0f);
        glVertex3f(1.0f, 1.0f, 0.0f);
        glEnd();
        glDisable(GL_RESCALE_NORMAL);
        glDisable(GL_LIGHTING);
        glLoadIdentity();
        check_level("rescale_normal_rescales", 0.0, 0.0, 127.5);
    }

    /* Client arrays (WebGL has none; Emscripten copies them per draw).
     * An indexed draw reads the vertices its indices name: here the last
     * three of 1000, where Emscripten copied the first `count` (3). */
    {
        enum { N = 1000 };
        static float pos[N][3], rgb[N][3];
        for (int i = 0; i < N; i++) {
            pos[i][0] = pos[i][1] = 0.9f; /* a corner, off the centre */
            pos[i][2] = 0.0f;
            rgb[i][0] = 1.0f;
            rgb[i][1] = rgb[i][2] = 0.0f;
        }
        const float tri[3][2] = {{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.0f, 0.5f}};
        for (int k = 0; k < 3; k++) {
            pos[N - 3 + k][0] = tri[k][0];
            pos[N - 3 + k][1] = tri[k][1];
            rgb[N - 3 + k][0] = 0.0f;
            rgb[N - 3 + k][1] = 1.0f;
        }
        const GLuint idx[3] = {N - 3, N - 2, N - 1};
        ortho_frame();
        glDisable(GL_LIGHTING);
        glDisable(GL_DEPTH_TEST);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_COLOR_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, pos);
        glColorPointer(3, GL_FLOAT, 0, rgb);
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, idx);
        unsigned char c[3];
        pixel(SIZE / 2, SIZE / 2, c);
        snprintf(why, sizeof why, "centre (%d, %d, %d), expected (0, 255, 0)", c[0], c[1], c[2]);
        report("indexed_client_arrays_read_their_indices", c[0] == 0 && c[1] == 255 && c[2] == 0, why);

        /* More than 2 MB of one array (Emscripten's temporary buffers stop
         * there, and the copy threw): 200 000 vertices, all but the last
         * triangle degenerate at a corner. */
        enum { BIG = 200001 };
        float(*big)[3] = calloc(BIG, sizeof *big);
        if (!big) {
            report("client_arrays_over_2mb", 0, "out of memory");
        } else {
            for (int i = 0; i < BIG - 3; i++)
                big[i][0] = big[i][1] = 0.9f;
            for (int k = 0; k < 3; k++) {
                big[BIG - 3 + k][0] = tri[k][0];
                big[BIG - 3 + k][1] = tri[k][1];
            }
            ortho_frame();
            glDisableClientState(GL_COLOR_ARRAY);
            glColor3f(0.0f, 0.0f, 1.0f);
            glVertexPointer(3, GL_FLOAT, 0, big);
            glDrawArrays(GL_TRIANGLES, 0, BIG);
            pixel(SIZE / 2, SIZE / 2, c);
            snprintf(why, sizeof why, "centre (%d, %d, %d), expected (0, 0, 255)", c[0], c[1], c[2]);
            report("client_arrays_over_2mb", c[0] == 0 && c[1] == 0 && c[2] == 255, why);
            free(big);
        }
        glDisableClientState(GL_VERTEX_ARRAY);
    }

    /* glPolygonMode(GL_LINE) of a glDrawElements from buffer objects:
     * gl4es draws it as a list of lines from its own copy, whose pointers
     * were taken for offsets into the bound buffer, and drew nothing. */
    {
        const float tri[3][3] = {{-0.5f, -0.5f, 0.0f}, {0.5f, -0.5f, 0.0f}, {0.0f, 0.5f, 0.0f}};
        const GLuint idx[3] = {0, 1, 2};
        GLuint buf[2];
        glGenBuffers(2, buf);
        glBindBuffer(GL_ARRAY_BUFFER, buf[0]);
        glBufferData(GL_ARRAY_BUFFER, sizeof tri, tri, GL_STATIC_DRAW);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buf[1]);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
        ortho_frame();
        glColor3f(1.0f, 1.0f, 1.0f);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, NULL);
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, NULL);
        glDisableClientState(GL_VERTEX_ARRAY);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
        glDeleteBuffers(2, buf);
        /* The triangle's inside stays black. */
        const int lit = bottom_edge_lit();
        unsigned char in[3];
        pixel(SIZE / 2, SIZE / 2 - 4, in);
        snprintf(why, sizeof why, "bottom edge %s, inside (%d, %d, %d): expected a white edge, a black inside",
                 lit ? "white" : "not drawn", in[0], in[1], in[2]);
        report("line_mode_from_buffer_objects", lit && in[0] == 0 && in[1] == 0 && in[2] == 0, why);
    }

    /* glPolygonMode(GL_LINE) of a glBegin/glEnd of more than 65536
     * vertices: its line indices were GLushort, and wrapped.  All but the
     * last triangle degenerate at a corner; the last one's edges drawn. */
    {
        enum { N = 70002 };
        const float tri[3][2] = {{-0.5f, -0.5f}, {0.5f, -0.5f}, {0.0f, 0.5f}};
        ortho_frame();
        glDisable(GL_LIGHTING);
        glColor3f(1.0f, 1.0f, 1.0f);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < N - 3; i++)
            glVertex2f(0.9f, 0.9f);
        for (int k = 0; k < 3; k++)
            glVertex2f(tri[k][0], tri[k][1]);
        glEnd();
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        report("line_mode_past_65536_vertices", bottom_edge_lit(),
               "the last triangle's bottom edge is not drawn: expected white near (32, 16)");
    }

    /* glDrawPixels draws through gl4es's blit, whose texture update
     * touched texture 0 (generateMipmap, texParameter): no error either. */
    glFinish();
    e = glGetError();
    snprintf(why, sizeof why, "glGetError() = 0x%04x after the glDrawPixels frames", (unsigned)e);
    report("no_error_from_texture_0", e == GL_NO_ERROR, why);
    /* The lighting shader itself, vertex by vertex. */
    static const struct lit_case lit_cases[] = {
        {"vertex_lighting_directional", {1, 1, 1, 0}, {0, 0, -1}, 180.0f, 0.0f, {1, 0, 0}, 0},
        {"vertex_lighting_positional_local_viewer", {40, 20, 30, 1}, {0, 0, -1}, 180.0f, 0.0f, {0.5f, 0.01f, 0.0002f}, 1},
        {"vertex_lighting_spot", {32, 32, 40, 1}, {0.1f, 0.2f, -1}, 40.0f, 3.0f, {1, 0, 0}, 0},
    };
    for (size_t i = 0; i < sizeof lit_cases / sizeof lit_cases[0]; i++)
        check_vertex_lighting(&lit_cases[i]);
    printf("%d of the checks failed\n", failures);
    return failures ? 1 : 0;
}
