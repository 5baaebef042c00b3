/* export_c.c - the frame as a standalone C program (see glcalls.h).
 *
 * The program is what a student would write after the lecture: one file,
 * GLUT, legacy GL, the slides' icosahedron and recursion.  Its state
 * calls come from glcalls.c, the generator behind the window's panel, and
 * its geometry from the same tables and arithmetic as render.c's
 * immediate path, so its image equals shading-render's. */
#include "shading/glcalls.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "shading/file_write.h"
#include "shading/mesh.h"

static const char *const prologue =
    "#include <math.h>\n"
    "#include <stdio.h>\n"
    "#include <stdlib.h>\n"
    "#ifdef SHADING_EXPORT_HEADLESS\n"
    "#include <GL/osmesa.h>\n"
    "#else\n"
    "#include <GL/glut.h>\n"
    "#endif\n"
    "#include <GL/gl.h>\n"
    "\n";

/* Slides 52-53, 55-56 and 61-65, with what mesh.c fixes. */
static const char *const geometry =
    "/* Slide 52, with the digit the slide lost restored: X = sqrt((5 - sqrt 5) / 10)\n"
    " * puts every vertex on the unit sphere (the slide prints .52573112119133606). */\n"
    "#define X .525731112119133606\n"
    "#define Z .850650808352039932\n"
    "static GLfloat vdata[12][3] = {\n"
    "    {-X, 0.0, Z}, {X, 0.0, Z}, {-X, 0.0, -Z}, {X, 0.0, -Z},\n"
    "    {0.0, Z, X}, {0.0, Z, -X}, {0.0, -Z, X}, {0.0, -Z, -X},\n"
    "    {Z, X, 0.0}, {-Z, X, 0.0}, {Z, -X, 0.0}, {-Z, -X, 0.0}\n"
    "};\n"
    "\n";

static const char *const sphere_functions =
    "/* Slide 56. */\n"
    "static void normalize(float v[3])\n"
    "{\n"
    "    GLfloat d = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);\n"
    "    v[0] /= d;\n"
    "    v[1] /= d;\n"
    "    v[2] /= d;\n"
    "}\n"
    "\n"
    "static void normCrossProd(float u[3], float v[3], float out[3])\n"
    "{\n"
    "    out[0] = u[1] * v[2] - u[2] * v[1];\n"
    "    out[1] = u[2] * v[0] - u[0] * v[2];\n"
    "    out[2] = u[0] * v[1] - u[1] * v[0];\n"
    "    normalize(out);\n"
    "}\n"
    "\n"
    "/* Slides 55 and 58: one face normal (flat), or the sphere normal at each\n"
    " * vertex, which on the unit sphere is the vertex itself. */\n"
    "static void drawTriangle(GLfloat v1[3], GLfloat v2[3], GLfloat v3[3])\n"
    "{\n"
    "    if (faceted) {\n"
    "        GLfloat d1[3], d2[3], n[3];\n"
    "        int k;\n"
    "        for (k = 0; k < 3; k++) {\n"
    "            d1[k] = v1[k] - v2[k];\n"
    "            d2[k] = v2[k] - v3[k];\n"
    "        }\n"
    "        normCrossProd(d1, d2, n);\n"
    "        glNormal3fv(n);\n"
    "        glVertex3fv(v1);\n"
    "        glVertex3fv(v2);\n"
    "        glVertex3fv(v3);\n"
    "    } else {\n"
    "        glNormal3fv(v1);\n"
    "        glVertex3fv(v1);\n"
    "        glNormal3fv(v2);\n"
    "        glVertex3fv(v2);\n"
    "        glNormal3fv(v3);\n"
    "        glVertex3fv(v3);\n"
    "    }\n"
    "}\n"
    "\n"
    "/* Slides 62-63: bisect each side and push the midpoints onto the sphere. */\n"
    "static void subdivide(GLfloat v1[3], GLfloat v2[3], GLfloat v3[3], int depth)\n"
    "{\n"
    "    GLfloat v12[3], v23[3], v31[3];\n"
    "    int i;\n"
    "    if (depth == 0) {\n"
    "        drawTriangle(v1, v2, v3);\n"
    "        return;\n"
    "    }\n"
    "    for (i = 0; i < 3; i++) {\n"
    "        v12[i] = (v1[i] + v2[i]) / 2.0;\n"
    "        v23[i] = (v2[i] + v3[i]) / 2.0;\n"
    "        v31[i] = (v3[i] + v1[i]) / 2.0;\n"
    "    }\n"
    "    normalize(v12);\n"
    "    normalize(v23);\n"
    "    normalize(v31);\n"
    "    subdivide(v1, v12, v31, depth - 1);\n"
    "    subdivide(v2, v23, v12, depth - 1);\n"
    "    subdivide(v3, v31, v23, depth - 1);\n"
    "    subdivide(v12, v23, v31, depth - 1);\n"
    "}\n"
    "\n";

static const char *const fan_function =
    "/* Slides 33-38: the colour-cycled fan.  The slide writes\n"
    " * glColor3f(i&0x04, i&0x02, i&0x01), that is 0 or 4, 0 or 2, 0 or 1; GL\n"
    " * clamps colours to [0,1], so this writes what GL sees: 0 or 1. */\n"
    "#define Pi 3.14159265358979323846\n"
    "static void fan(void)\n"
    "{\n"
    "    int i;\n"
    "    glBegin(GL_TRIANGLE_FAN);\n"
    "    glColor3f(1.0f, 1.0f, 1.0f); /* white */\n"
    "    glVertex2f(0.0f, 0.0f);\n"
    "    for (i = 0; i <= 8; ++i) {\n"
    "        glColor3f((i & 0x04) ? 1.0f : 0.0f, (i & 0x02) ? 1.0f : 0.0f, (i & 0x01) ? 1.0f : 0.0f);\n"
    "        glVertex2f(cos(i * Pi / 4), sin(i * Pi / 4));\n"
    "    }\n"
    "    glEnd();\n"
    "}\n"
    "\n";

static const char *const reshape_function =
    "/* DESIGN.md's view: the whole window, glOrtho 1.5 about the centre,\n"
    " * widened along the longer side. */\n"
    "static void reshape(int w, int h)\n"
    "{\n"
    "    GLdouble a;\n"
    "    if (h < 1)\n"
    "        h = 1;\n"
    "    if (w < 1)\n"
    "        w = 1;\n"
    "    a = (GLdouble)w / (GLdouble)h;\n"
    "    glViewport(0, 0, w, h);\n"
    "    glMatrixMode(GL_PROJECTION);\n"
    "    glLoadIdentity();\n"
    "    if (w >= h)\n"
    "        glOrtho(-1.5 * a, 1.5 * a, -1.5, 1.5, -10.0, 10.0);\n"
    "    else\n"
    "        glOrtho(-1.5, 1.5, -1.5 / a, 1.5 / a, -10.0, 10.0);\n"
    "    glMatrixMode(GL_MODELVIEW);\n"
    "    glLoadIdentity();\n"
    "}\n"
    "\n";

static const char *const mains =
    "#ifdef SHADING_EXPORT_HEADLESS\n"
    "/* Headless: draw one frame with OSMesa and write it as a binary PPM. */\n"
    "int main(int argc, char **argv)\n"
    "{\n"
    "    OSMesaContext ctx;\n"
    "    GLubyte *buf;\n"
    "    FILE *f;\n"
    "    int y, ok;\n"
    "    if (argc != 2) {\n"
    "        fprintf(stderr, \"usage: %s OUTPUT.ppm\\n\", argv[0]);\n"
    "        return 2;\n"
    "    }\n"
    "    buf = malloc((size_t)WIDTH * HEIGHT * 4);\n"
    "    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);\n"
    "    if (!buf || !ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {\n"
    "        fprintf(stderr, \"%s: cannot create an OSMesa context\\n\", argv[0]);\n"
    "        return 1;\n"
    "    }\n"
    "    init();\n"
    "    reshape(WIDTH, HEIGHT);\n"
    "    display();\n"
    "    glFinish();\n"
    "    f = fopen(argv[1], \"wb\");\n"
    "    if (!f) {\n"
    "        perror(argv[1]);\n"
    "        return 1;\n"
    "    }\n"
    "    fprintf(f, \"P6\\n%d %d\\n255\\n\", WIDTH, HEIGHT);\n"
    "    /* OSMesa's rows run bottom-up, as GL's do; a PPM's top-down. */\n"
    "    for (y = HEIGHT - 1; y >= 0; y--) {\n"
    "        const GLubyte *row = buf + (size_t)y * WIDTH * 4;\n"
    "        int x;\n"
    "        for (x = 0; x < WIDTH; x++)\n"
    "            fwrite(row + 4 * x, 1, 3, f);\n"
    "    }\n"
    "    ok = !ferror(f);\n"
    "    if (fclose(f) != 0 || !ok) {\n"
    "        perror(argv[1]);\n"
    "        remove(argv[1]);\n"
    "        return 1;\n"
    "    }\n"
    "    OSMesaDestroyContext(ctx);\n"
    "    free(buf);\n"
    "    return 0;\n"
    "}\n"
    "#else\n"
    "/* Slide 51's keys: arrows rotate, p switches fill and line, + and -\n"
    " * change the depth, q or Esc quits. */\n"
    "static void keyboard(unsigned char key, int x, int y)\n"
    "{\n"
    "    (void)x;\n"
    "    (void)y;\n"
    "    switch (key) {\n"
    "#ifdef SHADING_EXPORT_SPHERE\n"
    "    case '+': case '=': if (depth < 8) depth++; break;\n"
    "    case '-': if (depth > 0) depth--; break;\n"
    "#endif\n"
    "    case 'p':\n"
    "        line = !line;\n"
    "        glPolygonMode(GL_FRONT_AND_BACK, line ? GL_LINE : GL_FILL);\n"
    "        break;\n"
    "    case 'q': case 27: exit(0);\n"
    "    default: return;\n"
    "    }\n"
    "    glutPostRedisplay();\n"
    "}\n"
    "\n"
    "static void special(int key, int x, int y)\n"
    "{\n"
    "    (void)x;\n"
    "    (void)y;\n"
    "    switch (key) {\n"
    "    case GLUT_KEY_RIGHT: rot_y += 5.0f; break;\n"
    "    case GLUT_KEY_LEFT: rot_y -= 5.0f; break;\n"
    "    case GLUT_KEY_DOWN: rot_x += 5.0f; break;\n"
    "    case GLUT_KEY_UP: rot_x -= 5.0f; break;\n"
    "    default: return;\n"
    "    }\n"
    "    glutPostRedisplay();\n"
    "}\n"
    "\n"
    "int main(int argc, char **argv)\n"
    "{\n"
    "    glutInit(&argc, argv);\n"
    "    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);\n"
    "    glutInitWindowSize(WIDTH, HEIGHT);\n"
    "    glutCreateWindow(argv[0]);\n"
    "    init();\n"
    "    glutDisplayFunc(display);\n"
    "    glutReshapeFunc(reshape);\n"
    "    glutKeyboardFunc(keyboard);\n"
    "    glutSpecialFunc(special);\n"
    "    glutMainLoop();\n"
    "    return 0;\n"
    "}\n"
    "#endif\n";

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

char *sl_export_c(const sl_frame *f, int w, int h, const char *origin_raw)
{
    char origin[400], name[SL_SCENE_NAME_MAX];
    comment_safe(origin, sizeof origin, origin_raw);
    comment_safe(name, sizeof name, f->scene->name);
    const sl_scene *s = f->scene;
    const bool fan = s->object == SL_OBJECT_FAN;
    sl_text_buf b = {0};
    char rx[32], ry[32];
    sl_text_buf_printf(&b,
                       "/* Exported by shading-render %s (--export-c): the lab's state as a\n"
                       " * standalone program in the lecture's style.\n"
                       " *   %s\n"
                       " * Scene '%s', %s, %dx%d.\n"
                       " *   window:   cc -Wall THIS.c -lglut -lGL -lm && ./a.out\n"
                       " *   headless: cc -Wall -DSHADING_EXPORT_HEADLESS THIS.c -lOSMesa -lm\n"
                       " *             ./a.out out.ppm\n"
                       " */\n",
                       SHADING_VERSION, origin, name,
                       fan ? "the fan of slides 33-38"
                           : f->faceted ? "flat (face normals)"
                                        : f->depth ? "subdivided, sphere normals"
                                                   : "interpolated, sphere normals",
                       w, h);
    sl_text_buf_printf(&b, "%s", prologue);
    if (!fan)
        sl_text_buf_printf(&b, "#define SHADING_EXPORT_SPHERE 1\n");
    sl_text_buf_printf(&b, "#define WIDTH %d\n#define HEIGHT %d\n\n", w, h);
    if (!fan) {
        sl_text_buf_printf(&b, "%s", geometry);
        sl_text_buf_printf(&b,
                           "/* Slide 53, counter-clockwise from outside.  The slide's third face\n"
                           " * {4,9,5} is the one wound inward; {9,4,5} is the same triangle wound\n"
                           " * like the other nineteen. */\n"
                           "static GLuint tindices[20][3] = {\n");
        for (int i = 0; i < 20; i++)
            sl_text_buf_printf(&b, "%s{%u,%u,%u}%s", i % 5 == 0 ? "    " : " ",
                               (unsigned)sl_ico_faces[i][0], (unsigned)sl_ico_faces[i][1],
                               (unsigned)sl_ico_faces[i][2],
                               i == 19 ? "\n" : i % 5 == 4 ? ",\n" : ",");
        sl_text_buf_printf(&b, "};\n\n");
        sl_text_buf_printf(&b,
                           "static int depth = %d;      /* subdivision depth (+ and -) */\n"
                           "static int faceted = %d;    /* 1: flat mode, a face normal per triangle */\n",
                           f->depth, f->faceted ? 1 : 0);
    }
    sl_text_buf_printf(&b,
                       "#ifndef SHADING_EXPORT_HEADLESS\n"
                       "static int line = %d;       /* glPolygonMode GL_LINE (p) */\n"
                       "#endif\n"
                       "static GLfloat rot_x = %s, rot_y = %s; /* degrees (arrows) */\n\n",
                       f->line ? 1 : 0, sl_glcalls_float(f->rot_x, rx), sl_glcalls_float(f->rot_y, ry));
    sl_text_buf_printf(&b, "%s%s", fan ? fan_function : sphere_functions, reshape_function);

    /* init(): the state, set once under the identity modelview, so the
     * light positions are in eye coordinates (slide 4's warning). */
    sl_text_buf_printf(&b, "static void init(void)\n{\n");
    sl_text_buf_printf(&b, "    glClearColor(0.0, 0.0, 0.0, 1.0);\n");
    sl_glcalls_state(&b, f, "    ");
    sl_text_buf_printf(&b, "}\n\n");

    sl_text_buf_printf(&b, "static void display(void)\n{\n");
    if (!fan)
        sl_text_buf_printf(&b, "    int i;\n");
    sl_text_buf_printf(&b, "    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);\n"
                           "    glLoadIdentity();\n");
    /* The angles are the variables the arrow keys change. */
    sl_text_buf_printf(&b, "    glRotatef(rot_x, 1.0, 0.0, 0.0);\n"
                           "    glRotatef(rot_y, 0.0, 1.0, 0.0);\n");
    if (s->scale[0] != 1.0f || s->scale[1] != 1.0f || s->scale[2] != 1.0f) {
        char x[32], y[32], z[32];
        sl_text_buf_printf(&b, "    glScalef(%s, %s, %s);\n", sl_glcalls_float(s->scale[0], x),
                           sl_glcalls_float(s->scale[1], y), sl_glcalls_float(s->scale[2], z));
    }
    if (fan)
        sl_text_buf_printf(&b, "    fan();\n");
    else
        sl_text_buf_printf(&b,
                           "    glBegin(GL_TRIANGLES);\n"
                           "    for (i = 0; i < 20; i++)\n"
                           "        subdivide(&vdata[tindices[i][0]][0], &vdata[tindices[i][1]][0],\n"
                           "                  &vdata[tindices[i][2]][0], depth);\n"
                           "    glEnd();\n");
    sl_text_buf_printf(&b, "    glFlush();\n}\n\n");
    sl_text_buf_printf(&b, "%s", mains);
    if (b.failed) {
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
