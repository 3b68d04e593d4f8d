/* two_sided: GL_LIGHT_MODEL_TWO_SIDE with a front and a distinct back material, in a single-buffered window
 * (GLUT_SINGLE: display ends with glFlush, the frame is read from GL_FRONT). 3 lit objects: an open gluCylinder
 * (GLU_SMOOTH normals, no caps) tipped towards the viewer so its inside, its back faces, shows; a tessellated
 * sheet turned 160° about y, so its back faces the viewer; and a glutSolidSphere (front faces only) for
 * comparison. Each sets its own GL_FRONT and GL_BACK materials.
 * Window 400×300, single-buffered, gluPerspective(35, 4/3, 1, 30) and gluLookAt(0, 1.5, 8, 0, 0, 0, 0, 1, 0).
 * GL_LIGHT0 is positional, placed after gluLookAt (world space), in front of the scene and above it.
 */
#include <GL/freeglut.h>
#include "import_program.h"

#define WIDTH 400
#define HEIGHT 300
#define SHEET_CELLS 12

static GLUquadric *quadric;

static void sheet(void)
{
    int i, j;
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_QUADS);
    for (j = 0; j < SHEET_CELLS; j++)
        for (i = 0; i < SHEET_CELLS; i++) {
            GLfloat x0 = -1.0f + 2.0f * (GLfloat)i / SHEET_CELLS, x1 = -1.0f + 2.0f * (GLfloat)(i + 1) / SHEET_CELLS;
            GLfloat y0 = -1.0f + 2.0f * (GLfloat)j / SHEET_CELLS, y1 = -1.0f + 2.0f * (GLfloat)(j + 1) / SHEET_CELLS;
            glVertex3f(x0, y0, 0.0f); glVertex3f(x1, y0, 0.0f); glVertex3f(x1, y1, 0.0f); glVertex3f(x0, y1, 0.0f);
        }
    glEnd();
}

static void display(void)
{
    static const GLfloat lamp_position[4] = {0.5f, 3.0f, 6.0f, 1.0f};
    static const GLfloat sky[3] = {0.3f, 0.5f, 0.9f}, sky_ambient[3] = {0.08f, 0.12f, 0.22f};
    static const GLfloat amber[3] = {0.9f, 0.6f, 0.1f}, amber_ambient[3] = {0.25f, 0.15f, 0.03f};
    static const GLfloat mint[3] = {0.4f, 0.85f, 0.5f}, mint_ambient[3] = {0.1f, 0.2f, 0.12f};
    static const GLfloat crimson[3] = {0.8f, 0.1f, 0.25f}, crimson_ambient[3] = {0.2f, 0.03f, 0.06f};
    static const GLfloat ivory[3] = {0.85f, 0.82f, 0.7f}, ivory_ambient[3] = {0.2f, 0.2f, 0.17f};
    static const GLfloat shine[3] = {0.5f, 0.5f, 0.5f}, dull[3] = {0.05f, 0.05f, 0.05f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.5, 8.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, lamp_position);

    glPushMatrix();
    glTranslatef(-1.7f, -0.2f, 0.0f);
    glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);  /* its open end, at z = 0, turns towards the viewer */
    glRotatef(180.0f, 0.0f, 1.0f, 0.0f);
    glTranslatef(0.0f, 0.0f, -1.4f);
    set_material(GL_FRONT, sky_ambient, sky, shine, 30.0f);
    set_material(GL_BACK, amber_ambient, amber, dull, 5.0f);
    gluCylinder(quadric, 0.8, 0.8, 1.4, 32, 4);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.2f, 0.1f, 0.0f);
    glRotatef(160.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(-10.0f, 1.0f, 0.0f, 0.0f);
    set_material(GL_FRONT, mint_ambient, mint, shine, 20.0f);
    set_material(GL_BACK, crimson_ambient, crimson, shine, 40.0f);
    sheet();
    glPopMatrix();

    glPushMatrix();
    glTranslatef(2.7f, -0.6f, 0.5f);
    set_material(GL_FRONT, ivory_ambient, ivory, shine, 50.0f);
    set_material(GL_BACK, crimson_ambient, crimson, shine, 40.0f);
    glutSolidSphere(0.6, 24, 16);
    glPopMatrix();

    glFlush();
    capture_frame(GL_FRONT);
}

static void reshape(int width, int height)
{
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(35.0, (double)width / (double)height, 1.0, 30.0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_SINGLE | GLUT_DEPTH);
    glutInitWindowSize(WIDTH, HEIGHT);
    glutCreateWindow("two_sided");
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    quadric = gluNewQuadric();
    gluQuadricNormals(quadric, GLU_SMOOTH);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
