/* flat: glShadeModel(GL_FLAT), where each triangle takes its provoking vertex's colour (GL 2.1 §2.14.7, Table
 * 2.12: the last vertex of a triangle, strip, fan, quad and quad strip, the first of a polygon): a
 * glutSolidSphere, a GL_POLYGON hexagon and GL_QUADS with a colour per vertex under GL_COLOR_MATERIAL, so the
 * wrong vertex would show (3 lit objects).
 * Window 360×270, double-buffered, gluPerspective(35, 4/3, 1, 20), gluLookAt(0, 1.5, 7, 0, 0, 0, 0, 1, 0);
 * GL_LIGHT0 positional after gluLookAt.
 */
#include <GL/freeglut.h>
#include <math.h>
#include "import_program.h"

#define WIDTH 360
#define HEIGHT 270

static void display(void)
{
    static const GLfloat light_position[4] = {2.0f, 3.0f, 4.0f, 1.0f};
    static const GLfloat blue[3] = {0.2f, 0.35f, 0.9f}, dim[3] = {0.05f, 0.05f, 0.1f}, white[3] = {1, 1, 1};
    static const GLfloat corners[6][3] = {{1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}, {1, 0, 1}};
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.5, 7.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);

    glPushMatrix();
    glTranslatef(-1.6f, 0.0f, 0.0f);
    set_material(GL_FRONT, dim, blue, white, 30.0f);
    glutSolidSphere(0.9, 14, 10);
    glPopMatrix();

    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glPushMatrix();
    glTranslatef(1.2f, 0.9f, 0.0f);
    glBegin(GL_POLYGON);
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (i = 0; i < 6; i++) {
        double angle = i * 3.14159265358979 / 3.0;
        glColor3fv(corners[i]);
        glVertex3f((GLfloat)(0.8 * cos(angle)), (GLfloat)(0.8 * sin(angle)), 0.0f);
    }
    glEnd();
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.6f, -1.3f, 0.0f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    glBegin(GL_QUADS);
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (i = 0; i < 3; i++) {
        GLfloat x = -1.2f + 0.9f * (GLfloat)i;
        glColor3fv(corners[i]); glVertex3f(x, -0.4f, 0.0f);
        glColor3fv(corners[i + 1]); glVertex3f(x + 0.8f, -0.4f, 0.0f);
        glColor3fv(corners[i + 2]); glVertex3f(x + 0.8f, 0.4f, 0.0f);
        glColor3fv(corners[i + 3]); glVertex3f(x, 0.4f, 0.0f);
    }
    glEnd();
    glPopMatrix();
    glDisable(GL_COLOR_MATERIAL);

    capture_frame(GL_BACK);
    glutSwapBuffers();
}

static void reshape(int width, int height)
{
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(35.0, (double)width / (double)height, 1.0, 20.0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(WIDTH, HEIGHT);
    glutCreateWindow("flat");
    glClearColor(0.12f, 0.12f, 0.12f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glShadeModel(GL_FLAT);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
