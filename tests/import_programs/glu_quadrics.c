/* glu_quadrics: GLU's quadrics through one GLUquadric with GLU_SMOOTH normals (3 lit objects): gluSphere,
 * gluCylinder (tilted, with a gluDisk closing its top) and a gluDisk lying flat under them as a lit floor
 * (4 lit objects in all).
 * Window 320×240, double-buffered, glFrustum(-0.6, 0.6, -0.45, 0.45, 1, 20) and gluLookAt(0, 2.5, 6, 0, 0, 0,
 * 0, 1, 0). GL_LIGHT0 is directional, placed under a glRotatef(50, 0, 1, 0) after gluLookAt; GL_LIGHT1 a
 * positional spotlight above the scene (cutoff 30°, exponent 8, constant/linear/quadratic attenuation
 * 1/0.1/0.05), placed after gluLookAt, pointing down at the sphere.
 */
#include <GL/freeglut.h>
#include "import_program.h"

#define WIDTH 320
#define HEIGHT 240

static GLUquadric *quadric;

static void display(void)
{
    static const GLfloat sun_position[4] = {0.0f, 0.6f, 1.0f, 0.0f};
    static const GLfloat spot_position[4] = {-1.0f, 3.5f, 0.5f, 1.0f};
    static const GLfloat spot_direction[3] = {0.0f, -1.0f, -0.15f};
    static const GLfloat orange[3] = {0.85f, 0.45f, 0.12f}, orange_ambient[3] = {0.2f, 0.1f, 0.03f};
    static const GLfloat teal[3] = {0.1f, 0.6f, 0.6f}, teal_ambient[3] = {0.03f, 0.15f, 0.15f};
    static const GLfloat purple[3] = {0.55f, 0.25f, 0.7f}, purple_ambient[3] = {0.12f, 0.06f, 0.15f};
    static const GLfloat floor_colour[3] = {0.6f, 0.6f, 0.55f}, floor_ambient[3] = {0.15f, 0.15f, 0.14f};
    static const GLfloat shine[3] = {0.7f, 0.7f, 0.7f}, none[3] = {0.0f, 0.0f, 0.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 2.5, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glPushMatrix();
    glRotatef(50.0f, 0.0f, 1.0f, 0.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, sun_position);
    glPopMatrix();
    glLightfv(GL_LIGHT1, GL_POSITION, spot_position);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, spot_direction);

    glPushMatrix();
    glTranslatef(-1.0f, 0.0f, 0.0f);
    set_material(GL_FRONT, orange_ambient, orange, shine, 50.0f);
    gluSphere(quadric, 0.9, 32, 24);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.4f, -0.9f, -0.3f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    set_material(GL_FRONT, teal_ambient, teal, shine, 20.0f);
    gluCylinder(quadric, 0.6, 0.4, 1.6, 32, 6);
    glTranslatef(0.0f, 0.0f, 1.6f);
    set_material(GL_FRONT, purple_ambient, purple, shine, 20.0f);
    gluDisk(quadric, 0.1, 0.4, 32, 3);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.0f, -0.9f, 0.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    set_material(GL_FRONT, floor_ambient, floor_colour, none, 0.0f);
    gluDisk(quadric, 0.0, 3.0, 48, 12);
    glPopMatrix();

    capture_frame(GL_BACK);
    glutSwapBuffers();
}

static void reshape(int width, int height)
{
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.45, 0.45, 1.0, 20.0);
}

int main(int argc, char **argv)
{
    static const GLfloat sun[4] = {0.6f, 0.6f, 0.6f, 1.0f};
    static const GLfloat spot[4] = {1.0f, 0.95f, 0.8f, 1.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(WIDTH, HEIGHT);
    glutCreateWindow("glu_quadrics");
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, sun);
    glLightfv(GL_LIGHT0, GL_SPECULAR, sun);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, spot);
    glLightfv(GL_LIGHT1, GL_SPECULAR, spot);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 30.0f);
    glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 8.0f);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.05f);
    quadric = gluNewQuadric();
    gluQuadricNormals(quadric, GLU_SMOOTH);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
