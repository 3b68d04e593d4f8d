/* look_at_on_projection: the classic mistake, gluLookAt on the projection stack. GL lights in eye space, after
 * the modelview only, so the lighting's eye is at the world's origin (inside the sphere) while the picture is
 * seen from (1.5, 2, 6): the import carries the projection as its matrix ("matrix", glLoadMatrix), since it is
 * neither glFrustum's nor glOrtho's, and its render is the program's frame.
 * Window 320×240, double-buffered, gluPerspective(40, 4/3, 1, 20) then gluLookAt(1.5, 2, 6, 0, 0, 0, 0, 1, 0) on
 * GL_PROJECTION; an identity modelview; GL_LIGHT0 positional at (2, 3, 3), a local viewer.
 */
#include <GL/freeglut.h>
#include "import_program.h"

#define WIDTH 320
#define HEIGHT 240

static void display(void)
{
    static const GLfloat ambient[3] = {0.2f, 0.1f, 0.05f}, diffuse[3] = {0.8f, 0.5f, 0.2f};
    static const GLfloat specular[3] = {0.7f, 0.7f, 0.7f};
    static const GLfloat light[4] = {2.0f, 3.0f, 3.0f, 1.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    set_material(GL_FRONT, ambient, diffuse, specular, 20.0f);
    glutSolidSphere(1.0, 24, 16);
    capture_frame(GL_BACK);
    glutSwapBuffers();
}

static void reshape(int width, int height)
{
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)width / (double)height, 1.0, 20.0);
    gluLookAt(1.5, 2.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);  /* the mistake: it belongs on GL_MODELVIEW */
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(WIDTH, HEIGHT);
    glutCreateWindow("look_at_on_projection");
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
