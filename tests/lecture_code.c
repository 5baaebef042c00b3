/*
 * lecture_code.c - slides 52-67 as the lecture writes them.
 *
 * Kept deliberately close to the slides, globals and all: it is the
 * independent witness the renderer is compared with, so it shares no code
 * with src/.  Only what is not C was changed: the OCR's "o.o" is 0.0, and
 * slide 54's loop is wrapped in functions.  X is the slide's value, digit
 * slip included (.52573112119133606; the true value is .525731112119...).
 */
#include "lecture_code.h"

#include <GL/gl.h>
#include <math.h>

#define X .52573112119133606
#define Z .850650808352039932

static GLfloat vdata[12][3] = {
    {-X, 0.0, Z}, {X, 0.0, Z}, {-X, 0.0, -Z}, {X, 0.0, -Z},
    {0.0, Z, X}, {0.0, Z, -X}, {0.0, -Z, X}, {0.0, -Z, -X},
    {Z, X, 0.0}, {-Z, X, 0.0}, {Z, -X, 0.0}, {-Z, -X, 0.0},
};

static GLuint tindices[20][3] = {
    {1, 4, 0}, {4, 9, 0}, {4, 9, 5}, {8, 5, 4}, {1, 8, 4},
    {1, 10, 8}, {10, 3, 8}, {8, 3, 5}, {3, 2, 5}, {3, 7, 2},
    {3, 10, 7}, {10, 6, 7}, {6, 11, 7}, {6, 0, 11}, {6, 1, 0},
    {10, 1, 6}, {11, 0, 9}, {2, 11, 9}, {5, 2, 9}, {11, 2, 7},
};

static GLfloat d1[3], d2[3], n[3];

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

static void icoNormVec(int i)
{
    int k;
    for (k = 0; k < 3; k++) {
        d1[k] = vdata[tindices[i][0]][k] - vdata[tindices[i][1]][k];
        d2[k] = vdata[tindices[i][1]][k] - vdata[tindices[i][2]][k];
    }
    normCrossProd(d1, d2, n);
    glNormal3fv(n);
}

static void drawTriangle(GLfloat v1[3], GLfloat v2[3], GLfloat v3[3])
{
    /* Slide 58's sphere normals. */
    glNormal3fv(v1);
    glVertex3fv(v1);
    glNormal3fv(v2);
    glVertex3fv(v2);
    glNormal3fv(v3);
    glVertex3fv(v3);
}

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

static void init(void)
{
    /* Slides 66-67. */
    GLfloat light_ambient[] = {0.2, 0.2, 0.2, 1.0};
    GLfloat light_diffuse[] = {1.0, 1.0, 1.0, 1.0};
    GLfloat light_specular[] = {0.0, 0.0, 0.0, 1.0};
    glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, light_specular);
    GLfloat mat_specular[] = {0.0, 0.0, 0.0, 1.0};
    GLfloat mat_diffuse[] = {0.8, 0.6, 0.4, 1.0};
    GLfloat mat_ambient[] = {0.8, 0.6, 0.4, 1.0};
    GLfloat mat_shininess = {20.0};
    glMaterialfv(GL_FRONT, GL_SPECULAR, mat_specular);
    glMaterialfv(GL_FRONT, GL_AMBIENT, mat_ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mat_diffuse);
    glMaterialf(GL_FRONT, GL_SHININESS, mat_shininess);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.0, 0.0, 0.0, 1.0);
}

static void reshape(int w, int h)
{
    /* docs/design.md's view contract. */
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w >= h)
        glOrtho(-1.5 * w / h, 1.5 * w / h, -1.5, 1.5, -10, 10);
    else
        glOrtho(-1.5, 1.5, -1.5 * h / w, 1.5 * h / w, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

void lecture_display(int mode, int depth, float rot_x, float rot_y, int w, int h, int printed_faces)
{
    int i;
    if (!printed_faces) {
        tindices[2][0] = 9;
        tindices[2][1] = 4;
    } else {
        tindices[2][0] = 4;
        tindices[2][1] = 9;
    }
    init();
    reshape(w, h);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(rot_x, 1.0, 0.0, 0.0);
    glRotatef(rot_y, 0.0, 1.0, 0.0);
    if (mode == LECTURE_FLAT) {
        /* Slide 54. */
        glShadeModel(GL_FLAT);
        glBegin(GL_TRIANGLES);
        for (i = 0; i < 20; i++) {
            icoNormVec(i);
            glVertex3fv(&vdata[tindices[i][0]][0]);
            glVertex3fv(&vdata[tindices[i][1]][0]);
            glVertex3fv(&vdata[tindices[i][2]][0]);
        }
        glEnd();
    } else if (mode == LECTURE_INTERPOLATE) {
        /* Slide 58. */
        glBegin(GL_TRIANGLES);
        for (i = 0; i < 20; i++) {
            glNormal3fv(&vdata[tindices[i][0]][0]);
            glVertex3fv(&vdata[tindices[i][0]][0]);
            glNormal3fv(&vdata[tindices[i][1]][0]);
            glVertex3fv(&vdata[tindices[i][1]][0]);
            glNormal3fv(&vdata[tindices[i][2]][0]);
            glVertex3fv(&vdata[tindices[i][2]][0]);
        }
        glEnd();
    } else {
        /* Slide 65. */
        glBegin(GL_TRIANGLES);
        for (i = 0; i < 20; i++)
            subdivide(&vdata[tindices[i][0]][0], &vdata[tindices[i][1]][0],
                      &vdata[tindices[i][2]][0], depth);
        glEnd();
    }
    glPopMatrix();
    glFlush();
}
