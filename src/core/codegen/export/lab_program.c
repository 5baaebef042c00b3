/* export: begin header */
/* lab_program.c - the program shading-render --export-c writes, kept as
 * real C so it is read, edited and compiled as code, not as strings.
 *
 * The build embeds this file into the core unchanged (cmake/embed_lines.cmake
 * turns it into an array of lines), and export_c.c copies it line by line,
 * acting on two marks only:
 *
 *   - A region between the comment lines "export: begin NAME" and
 *     "export: end NAME" is replaced, marks included, by the frame's own
 *     text: header (this comment becomes the export's header), size,
 *     faces (mesh.c's table), subdivision, polygon, rotation (the model's
 *     and the camera's angles), projection (glOrtho or glFrustum), state
 *     and modelview (the GL calls of glcalls.c, the window panel's
 *     generator: lights are placed in the modelview, in their frames).
 *
 *   - The branches of "#ifndef SHADING_TEMPLATE_FAN": the exporter keeps
 *     the sphere's or the fan's and drops the three directive lines, so an
 *     export holds only the code its object draws.  Every other directive
 *     (SHADING_EXPORT_HEADLESS, SHADING_EXPORT_SPHERE) belongs to the
 *     exported program and is copied as it is.
 *
 * What a region holds here is the text the exporter writes for
 * shading-render's default state (the lecture scene, flat, 512x512, no
 * rotation, the orthographic camera at home), so this file, compiled as
 * it is, is that export: the test export_template.* builds it headless
 * and with GLUT, sphere and fan branch, with -Wall -Wextra -Wpedantic
 * -Werror, and compares its image with shading-render's.  When a region's text changes, change the
 * exporter's with it.
 *   window:   cc -Wall lab_program.c -lglut -lGL -lm && ./a.out
 *   headless: cc -Wall -DSHADING_EXPORT_HEADLESS lab_program.c -lOSMesa -lm
 *             ./a.out out.ppm
 */
/* export: end header */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#ifdef SHADING_EXPORT_HEADLESS
#include <GL/osmesa.h>
#else
#include <GL/glut.h>
#endif
#include <GL/gl.h>

#ifndef SHADING_TEMPLATE_FAN
#define SHADING_EXPORT_SPHERE 1
#endif
/* export: begin size */
#define WIDTH 512
#define HEIGHT 512
/* export: end size */

#ifndef SHADING_TEMPLATE_FAN
/* Slide 52, with the digit the slide lost restored: X = sqrt((5 - sqrt 5) / 10)
 * puts every vertex on the unit sphere (the slide prints .52573112119133606). */
#define X .525731112119133606
#define Z .850650808352039932
static GLfloat vdata[12][3] = {
    {-X, 0.0, Z}, {X, 0.0, Z}, {-X, 0.0, -Z}, {X, 0.0, -Z},
    {0.0, Z, X}, {0.0, Z, -X}, {0.0, -Z, X}, {0.0, -Z, -X},
    {Z, X, 0.0}, {-Z, X, 0.0}, {Z, -X, 0.0}, {-Z, -X, 0.0}
};

/* Slide 53, counter-clockwise from outside.  The slide's third face
 * {4,9,5} is the one wound inward; {9,4,5} is the same triangle wound
 * like the other nineteen. */
static GLuint tindices[20][3] = {
/* export: begin faces */
    {1,4,0}, {4,9,0}, {9,4,5}, {8,5,4}, {1,8,4},
    {1,10,8}, {10,3,8}, {8,3,5}, {3,2,5}, {3,7,2},
    {3,10,7}, {10,6,7}, {6,11,7}, {6,0,11}, {6,1,0},
    {10,1,6}, {11,0,9}, {2,11,9}, {5,2,9}, {11,2,7}
/* export: end faces */
};

/* export: begin subdivision */
static int depth = 0;      /* subdivision depth (+ and -) */
static int faceted = 1;    /* 1: flat mode, a face normal per triangle */
/* export: end subdivision */
#endif
#ifndef SHADING_EXPORT_HEADLESS
/* export: begin polygon */
static int line = 0;       /* glPolygonMode GL_LINE (p) */
/* export: end polygon */
#endif
/* export: begin rotation */
static GLfloat rot_x = 0.0, rot_y = 0.0; /* degrees (arrows) */
static GLfloat yaw = 0.0, pitch = 0.0; /* the camera's orbit ([ ] { }) */
/* export: end rotation */

#ifndef SHADING_TEMPLATE_FAN
/* Slide 56. */
static void normalize(float v[3])
{
    GLfloat d = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    v[0] /= d;
    v[1] /= d;
    v[2] /= d;
}

static void normCrossProd(float u[3], float v[3], float out[3])
{
    out[0] = u[1] * v[2] - u[2] * v[1];
    out[1] = u[2] * v[0] - u[0] * v[2];
    out[2] = u[0] * v[1] - u[1] * v[0];
    normalize(out);
}

/* Slides 55 and 58: one face normal (flat), or the sphere normal at each
 * vertex, which on the unit sphere is the vertex itself. */
static void drawTriangle(GLfloat v1[3], GLfloat v2[3], GLfloat v3[3])
{
    if (faceted) {
        GLfloat d1[3], d2[3], n[3];
        int k;
        for (k = 0; k < 3; k++) {
            d1[k] = v1[k] - v2[k];
            d2[k] = v2[k] - v3[k];
        }
        normCrossProd(d1, d2, n);
        glNormal3fv(n);
        glVertex3fv(v1);
        glVertex3fv(v2);
        glVertex3fv(v3);
    } else {
        glNormal3fv(v1);
        glVertex3fv(v1);
        glNormal3fv(v2);
        glVertex3fv(v2);
        glNormal3fv(v3);
        glVertex3fv(v3);
    }
}

/* Slides 62-63: bisect each side and push the midpoints onto the sphere. */
static void subdivide(GLfloat v1[3], GLfloat v2[3], GLfloat v3[3], int depth)
{
    GLfloat v12[3], v23[3], v31[3];
    int i;
    if (depth == 0) {
        drawTriangle(v1, v2, v3);
        return;
    }
    for (i = 0; i < 3; i++) {
        v12[i] = (v1[i] + v2[i]) / 2.0;
        v23[i] = (v2[i] + v3[i]) / 2.0;
        v31[i] = (v3[i] + v1[i]) / 2.0;
    }
    normalize(v12);
    normalize(v23);
    normalize(v31);
    subdivide(v1, v12, v31, depth - 1);
    subdivide(v2, v23, v12, depth - 1);
    subdivide(v3, v31, v23, depth - 1);
    subdivide(v12, v23, v31, depth - 1);
}
#else
/* Slides 33-38: the colour-cycled fan.  The slide writes
 * glColor3f(i&0x04, i&0x02, i&0x01), that is 0 or 4, 0 or 2, 0 or 1; GL
 * clamps colours to [0,1], so this writes what GL sees: 0 or 1. */
#define Pi 3.14159265358979323846
static void fan(void)
{
    int i;
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 1.0f); /* white */
    glVertex2f(0.0f, 0.0f);
    for (i = 0; i <= 8; ++i) {
        glColor3f((i & 0x04) ? 1.0f : 0.0f, (i & 0x02) ? 1.0f : 0.0f, (i & 0x01) ? 1.0f : 0.0f);
        glVertex2f(cos(i * Pi / 4), sin(i * Pi / 4));
    }
    glEnd();
}
#endif

/* docs/design.md's view: the whole window; the shorter side shows +-1.5 in
 * the plane through the origin, 6 in front of the camera, widened along
 * the longer side; near 1 and far 20 hold the unit sphere at distance 6
 * whatever the orbit.  A frustum shows that +-1.5 as +-1.5 / 6 at its
 * near plane (similar triangles). */
static void reshape(int w, int h)
{
    GLdouble a;
    if (h < 1)
        h = 1;
    if (w < 1)
        w = 1;
    a = (GLdouble)w / (GLdouble)h;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    /* export: begin projection */
    if (w >= h)
        glOrtho(-1.5 * a, 1.5 * a, -1.5, 1.5, 1.0, 20.0);
    else
        glOrtho(-1.5, 1.5, -1.5 / a, 1.5 / a, 1.0, 20.0);
    /* export: end projection */
    glMatrixMode(GL_MODELVIEW);
}

static void init(void)
{
    glClearColor(0.0, 0.0, 0.0, 1.0);
    /* export: begin state */
    GLfloat model_ambient[] = {0.2, 0.2, 0.2, 1.0};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    GLfloat light0_ambient[] = {0.2, 0.2, 0.2, 1.0};
    GLfloat light0_diffuse[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat light0_specular[] = {0.0, 0.0, 0.0, 1.0};
    glLightfv(GL_LIGHT0, GL_AMBIENT, light0_ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light0_diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, light0_specular);
    glEnable(GL_LIGHT0);
    GLfloat mat_ambient[] = {0.8, 0.6, 0.4, 1.0};
    GLfloat mat_diffuse[] = {0.8, 0.6, 0.4, 1.0};
    GLfloat mat_specular[] = {0.0, 0.0, 0.0, 1.0};
    GLfloat mat_emission[] = {0.0, 0.0, 0.0, 1.0};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, mat_ambient);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, mat_diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mat_specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, mat_emission);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0);
    glEnable(GL_LIGHTING);
    glShadeModel(GL_FLAT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    /* export: end state */
}

static void display(void)
{
#ifndef SHADING_TEMPLATE_FAN
    int i;
#endif
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* Slides 3 and 20: glLightfv(GL_POSITION) is transformed by the
     * modelview in force, so each light is placed where its frame's
     * matrix is: after glLoadIdentity it moves with the viewer, after the
     * camera it stays in the scene, after the model's rotation it turns
     * with the sphere.  Placed here, every frame, the keys move them. */
    /* export: begin modelview */
    glLoadIdentity();
    glTranslatef(0.0, 0.0, -6.0);
    glRotatef(pitch, 1.0, 0.0, 0.0);
    glRotatef(yaw, 0.0, -1.0, 0.0);
    GLfloat light0_position[] = {0.0, 0.0, 1.0, 0.0};
    glLightfv(GL_LIGHT0, GL_POSITION, light0_position);
    glRotatef(rot_x, 1.0, 0.0, 0.0);
    glRotatef(rot_y, 0.0, 1.0, 0.0);
    /* export: end modelview */
#ifndef SHADING_TEMPLATE_FAN
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 20; i++)
        subdivide(&vdata[tindices[i][0]][0], &vdata[tindices[i][1]][0],
                  &vdata[tindices[i][2]][0], depth);
    glEnd();
#else
    fan();
#endif
    glFlush();
}

#ifdef SHADING_EXPORT_HEADLESS
/* Headless: draw one frame with OSMesa and write it as a binary PPM. */
int main(int argc, char **argv)
{
    OSMesaContext ctx;
    GLubyte *buf;
    FILE *f;
    int y, ok;
    if (argc != 2) {
        fprintf(stderr, "usage: %s OUTPUT.ppm\n", argv[0]);
        return 2;
    }
    buf = malloc((size_t)WIDTH * HEIGHT * 4);
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!buf || !ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "%s: cannot create an OSMesa context\n", argv[0]);
        return 1;
    }
    init();
    reshape(WIDTH, HEIGHT);
    display();
    glFinish();
    f = fopen(argv[1], "wb");
    if (!f) {
        perror(argv[1]);
        return 1;
    }
    fprintf(f, "P6\n%d %d\n255\n", WIDTH, HEIGHT);
    /* OSMesa's rows run bottom-up, as GL's do; a PPM's top-down. */
    for (y = HEIGHT - 1; y >= 0; y--) {
        const GLubyte *row = buf + (size_t)y * WIDTH * 4;
        int x;
        for (x = 0; x < WIDTH; x++)
            fwrite(row + 4 * x, 1, 3, f);
    }
    ok = !ferror(f);
    if (fclose(f) != 0 || !ok) {
        perror(argv[1]);
        remove(argv[1]);
        return 1;
    }
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
#else
/* Slide 51's keys: arrows rotate, p switches fill and line, + and -
 * change the depth, q or Esc quits; the lab's [ ] and { } orbit the
 * camera about y and about x. */
static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
#ifdef SHADING_EXPORT_SPHERE
    case '+': case '=': if (depth < 8) depth++; break;
    case '-': if (depth > 0) depth--; break;
#endif
    case '[': yaw -= 5.0f; break;
    case ']': yaw += 5.0f; break;
    case '{': pitch -= 5.0f; break;
    case '}': pitch += 5.0f; break;
    case 'p':
        line = !line;
        glPolygonMode(GL_FRONT_AND_BACK, line ? GL_LINE : GL_FILL);
        break;
    case 'q': case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

static void special(int key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case GLUT_KEY_RIGHT: rot_y += 5.0f; break;
    case GLUT_KEY_LEFT: rot_y -= 5.0f; break;
    case GLUT_KEY_DOWN: rot_x += 5.0f; break;
    case GLUT_KEY_UP: rot_x -= 5.0f; break;
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(WIDTH, HEIGHT);
    glutCreateWindow(argv[0]);
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMainLoop();
    return 0;
}
#endif
