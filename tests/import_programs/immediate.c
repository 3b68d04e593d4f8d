/* immediate: immediate mode, glBegin/glNormal/glColor/glVertex, one lit object per primitive type, each in its
 * own glPushMatrix block: GL_TRIANGLES (an octahedron, a normal per face), GL_QUADS (a box), GL_QUAD_STRIP
 * (an open cylinder's side), GL_TRIANGLE_STRIP (a curved band), GL_TRIANGLE_FAN (a dome) and GL_POLYGON (a
 * hexagon): 6 lit objects. GL_COLOR_MATERIAL (GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE) is on: the band and the
 * dome set glColor at each vertex inside glBegin/glEnd, the others once before glBegin. Under them an unlit floor
 * (glDisable(GL_LIGHTING)): one GL_QUADS of coloured tiles and a border shaded red to blue, glColor per vertex
 * (1 unlit object).
 * Window 400×300, double-buffered, gluPerspective(45, 4/3, 0.5, 40) and gluLookAt(0, 3, 8, 0, 0, 0, 0, 1, 0).
 * GL_LIGHT0 is a headlight: directional (0.3, 0.4, 1, 0), placed under the identity before gluLookAt.
 */
#include <GL/freeglut.h>
#include <math.h>
#include "import_program.h"

#define WIDTH 400
#define HEIGHT 300
#define PI 3.14159265358979f

static void octahedron(void)
{
    static const GLfloat corner[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    static const int face[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                   {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    int f, k;
    glBegin(GL_TRIANGLES);
    for (f = 0; f < 8; f++) {
        const GLfloat *a = corner[face[f][0]], *b = corner[face[f][1]], *c = corner[face[f][2]];
        glNormal3f(a[0] + b[0] + c[0], a[1] + b[1] + c[1], a[2] + b[2] + c[2]);  /* unit only after GL_NORMALIZE */
        for (k = 0; k < 3; k++)
            glVertex3fv(corner[face[f][k]]);
    }
    glEnd();
}

static void box(GLfloat x, GLfloat y, GLfloat z)
{
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);
    glVertex3f(-x, -y, z); glVertex3f(x, -y, z); glVertex3f(x, y, z); glVertex3f(-x, y, z);
    glNormal3f(0, 0, -1);
    glVertex3f(-x, y, -z); glVertex3f(x, y, -z); glVertex3f(x, -y, -z); glVertex3f(-x, -y, -z);
    glNormal3f(1, 0, 0);
    glVertex3f(x, -y, z); glVertex3f(x, -y, -z); glVertex3f(x, y, -z); glVertex3f(x, y, z);
    glNormal3f(-1, 0, 0);
    glVertex3f(-x, -y, -z); glVertex3f(-x, -y, z); glVertex3f(-x, y, z); glVertex3f(-x, y, -z);
    glNormal3f(0, 1, 0);
    glVertex3f(-x, y, z); glVertex3f(x, y, z); glVertex3f(x, y, -z); glVertex3f(-x, y, -z);
    glNormal3f(0, -1, 0);
    glVertex3f(-x, -y, -z); glVertex3f(x, -y, -z); glVertex3f(x, -y, z); glVertex3f(-x, -y, z);
    glEnd();
}

static void cylinder_side(GLfloat radius, GLfloat height, int slices)
{
    int i;
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= slices; i++) {
        GLfloat angle = 2.0f * PI * (GLfloat)i / (GLfloat)slices;
        glNormal3f(cosf(angle), 0.0f, -sinf(angle));
        glVertex3f(radius * cosf(angle), height, -radius * sinf(angle));
        glVertex3f(radius * cosf(angle), 0.0f, -radius * sinf(angle));
    }
    glEnd();
}

static void band(int steps)
{
    int i;
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= steps; i++) {
        GLfloat t = (GLfloat)i / (GLfloat)steps, angle = PI * (t - 0.5f) * 0.8f;
        glColor3f(0.9f * (1.0f - t) + 0.1f, 0.3f, 0.9f * t + 0.1f);
        glNormal3f(sinf(angle), 0.0f, cosf(angle));
        glVertex3f(1.2f * sinf(angle), 0.5f, 1.2f * cosf(angle) - 1.2f);
        glVertex3f(1.2f * sinf(angle), -0.5f, 1.2f * cosf(angle) - 1.2f);
    }
    glEnd();
}

static void dome(int slices)
{
    int i;
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 1.0f, 0.6f);
    glNormal3f(0.0f, 1.0f, 0.0f);
    glVertex3f(0.0f, 0.8f, 0.0f);
    for (i = 0; i <= slices; i++) {
        GLfloat angle = 2.0f * PI * (GLfloat)i / (GLfloat)slices;
        glColor3f(0.2f + 0.6f * (GLfloat)(i % 2), 0.7f, 0.3f);
        glNormal3f(0.8f * cosf(angle), 0.6f, -0.8f * sinf(angle));
        glVertex3f(cosf(angle), 0.0f, -sinf(angle));
    }
    glEnd();
}

static void hexagon(void)
{
    int i;
    glBegin(GL_POLYGON);
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (i = 0; i < 6; i++) {
        GLfloat angle = PI / 3.0f * (GLfloat)i;
        glVertex3f(0.8f * cosf(angle), 0.8f * sinf(angle), 0.0f);
    }
    glEnd();
}

static void unlit_floor(void)
{
    int i, j;
    glBegin(GL_QUADS);
    for (i = -4; i < 4; i++)
        for (j = -3; j < 3; j++) {
            GLfloat x = (GLfloat)i, z = (GLfloat)j;
            if ((i + j) % 2 == 0)
                glColor3f(0.55f, 0.5f, 0.4f);
            else
                glColor3f(0.3f, 0.3f, 0.35f);
            glVertex3f(x, 0.0f, z + 1.0f); glVertex3f(x + 1.0f, 0.0f, z + 1.0f);
            glVertex3f(x + 1.0f, 0.0f, z); glVertex3f(x, 0.0f, z);
        }
    /* a border along the front edge, shaded red to blue */
    glColor3f(0.8f, 0.1f, 0.1f); glVertex3f(-4.0f, 0.0f, 3.5f);
    glColor3f(0.1f, 0.1f, 0.8f); glVertex3f(4.0f, 0.0f, 3.5f);
    glColor3f(0.1f, 0.1f, 0.8f); glVertex3f(4.0f, 0.0f, 3.0f);
    glColor3f(0.8f, 0.1f, 0.1f); glVertex3f(-4.0f, 0.0f, 3.0f);
    glEnd();
}

static void display(void)
{
    static const GLfloat headlight[4] = {0.3f, 0.4f, 1.0f, 0.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, headlight);
    gluLookAt(0.0, 3.0, 8.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    glDisable(GL_LIGHTING);
    glPushMatrix();
    glTranslatef(0.0f, -1.0f, 0.0f);
    unlit_floor();
    glPopMatrix();
    glEnable(GL_LIGHTING);

    glPushMatrix();
    glTranslatef(-2.8f, 1.4f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    glColor3f(0.8f, 0.2f, 0.2f);
    octahedron();
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.0f, 1.4f, 0.0f);
    glRotatef(35.0f, 1.0f, 1.0f, 0.0f);
    glColor3f(0.2f, 0.5f, 0.85f);
    box(0.6f, 0.5f, 0.4f);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(2.8f, 0.8f, 0.0f);
    glRotatef(-20.0f, 1.0f, 0.0f, 0.0f);
    glColor3f(0.85f, 0.75f, 0.2f);
    cylinder_side(0.6f, 1.2f, 24);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-2.6f, -0.4f, 1.0f);
    band(16);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.0f, -1.0f, 0.8f);
    dome(20);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(2.6f, -0.3f, 1.2f);
    glRotatef(-15.0f, 0.0f, 1.0f, 0.0f);
    glColor3f(0.7f, 0.3f, 0.8f);
    hexagon();
    glPopMatrix();

    capture_frame(GL_BACK);
    glutSwapBuffers();
}

static void reshape(int width, int height)
{
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)width / (double)height, 0.5, 40.0);
}

int main(int argc, char **argv)
{
    static const GLfloat specular[4] = {0.4f, 0.4f, 0.4f, 1.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(WIDTH, HEIGHT);
    glutCreateWindow("immediate");
    glClearColor(0.12f, 0.1f, 0.1f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
