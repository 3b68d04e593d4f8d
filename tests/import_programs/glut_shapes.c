/* glut_shapes: freeglut's five solid shapes, each in its own glPushMatrix block with its own material:
 * glutSolidSphere, glutSolidTorus, glutSolidCube, glutSolidCone and glutSolidTeapot (5 lit objects).
 * Window 400×300, double-buffered, gluPerspective(40, 4/3, 1, 30) and gluLookAt(0, 2, 9, 0, 0, 0, 0, 1, 0).
 * GL_LIGHT0 is positional, placed after gluLookAt (world space, above right of the scene); GL_LIGHT1 a dim
 * directional fill light from the left, placed there too.
 */
#include <GL/freeglut.h>
#include "import_program.h"

#define WIDTH 400
#define HEIGHT 300

static void display(void)
{
    static const GLfloat key_position[4] = {3.0f, 4.0f, 5.0f, 1.0f};
    static const GLfloat fill_position[4] = {-1.0f, 0.2f, 0.3f, 0.0f};
    static const GLfloat red[3] = {0.75f, 0.12f, 0.1f}, red_ambient[3] = {0.2f, 0.03f, 0.03f};
    static const GLfloat gold[3] = {0.75f, 0.6f, 0.22f}, gold_ambient[3] = {0.25f, 0.2f, 0.07f};
    static const GLfloat green[3] = {0.15f, 0.6f, 0.2f}, green_ambient[3] = {0.03f, 0.15f, 0.05f};
    static const GLfloat blue[3] = {0.2f, 0.3f, 0.8f}, blue_ambient[3] = {0.05f, 0.07f, 0.2f};
    static const GLfloat white[3] = {0.8f, 0.8f, 0.78f}, grey[3] = {0.2f, 0.2f, 0.2f};
    static const GLfloat shine[3] = {0.6f, 0.6f, 0.6f}, dull[3] = {0.1f, 0.1f, 0.1f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 2.0, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, key_position);
    glLightfv(GL_LIGHT1, GL_POSITION, fill_position);

    glPushMatrix();
    glTranslatef(-3.0f, 1.1f, 0.0f);
    set_material(GL_FRONT, red_ambient, red, shine, 40.0f);
    glutSolidSphere(0.9, 32, 24);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.0f, 1.1f, 0.0f);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    set_material(GL_FRONT, gold_ambient, gold, shine, 60.0f);
    glutSolidTorus(0.28, 0.75, 20, 40);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(3.0f, 1.1f, 0.0f);
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    set_material(GL_FRONT, green_ambient, green, dull, 10.0f);
    glutSolidCube(1.3);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-1.7f, -1.6f, 0.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    set_material(GL_FRONT, blue_ambient, blue, shine, 30.0f);
    glutSolidCone(0.8, 1.8, 24, 10);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.7f, -1.0f, 0.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
    set_material(GL_FRONT, grey, white, shine, 80.0f);
    glutSolidTeapot(0.9);
    glPopMatrix();

    capture_frame(GL_BACK);
    glutSwapBuffers();
}

static void reshape(int width, int height)
{
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)width / (double)height, 1.0, 30.0);
}

int main(int argc, char **argv)
{
    static const GLfloat fill[4] = {0.25f, 0.25f, 0.35f, 1.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(WIDTH, HEIGHT);
    glutCreateWindow("glut_shapes");
    glClearColor(0.1f, 0.12f, 0.15f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, fill);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
