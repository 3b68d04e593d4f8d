/* unsupported: a lit glutSolidSphere the scene carries, and on top of it four things it cannot carry, each of
 * which the import names on stderr and in the preset's notes: a textured quad (glTexImage2D, GL_TEXTURE_2D),
 * fog (GL_FOG, over the whole frame), a blended quad (GL_BLEND) and lit GL_LINES (a ring round the sphere).
 * Not compared with its own frame (textures, fog, blending and lines are not in the scene).
 * Window 320×240, double-buffered, gluPerspective(40, 4/3, 1, 20), the camera at (0, 0, 6).
 */
#include <GL/freeglut.h>
#include <math.h>
#include "import_program.h"

#define WIDTH 320
#define HEIGHT 240

static GLuint texture;

static void display(void)
{
    static const GLfloat red[3] = {0.8f, 0.2f, 0.2f}, red_ambient[3] = {0.2f, 0.05f, 0.05f};
    static const GLfloat shine[3] = {0.5f, 0.5f, 0.5f};
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);

    set_material(GL_FRONT, red_ambient, red, shine, 30.0f);
    glutSolidSphere(1.0, 24, 16);

    glPushMatrix();
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glBegin(GL_LINES);  /* lit, no glDisable(GL_LIGHTING) */
    for (i = 0; i < 32; i++) {
        GLfloat a = 6.2831853f * (GLfloat)i / 32.0f, b = 6.2831853f * (GLfloat)(i + 1) / 32.0f;
        glNormal3f(cosf(a), 0.0f, sinf(a));
        glVertex3f(1.4f * cosf(a), 0.0f, 1.4f * sinf(a));
        glVertex3f(1.4f * cosf(b), 0.0f, 1.4f * sinf(b));
    }
    glEnd();
    glPopMatrix();

    glDisable(GL_LIGHTING);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, texture);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(-2.4f, -1.6f, -1.0f);
    glTexCoord2f(1, 0); glVertex3f(-1.4f, -1.6f, -1.0f);
    glTexCoord2f(1, 1); glVertex3f(-1.4f, -0.6f, -1.0f);
    glTexCoord2f(0, 1); glVertex3f(-2.4f, -0.6f, -1.0f);
    glEnd();
    glDisable(GL_TEXTURE_2D);

    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.2f, 0.6f, 1.0f, 0.5f);
    glBegin(GL_QUADS);
    glVertex3f(1.0f, 0.4f, 1.2f); glVertex3f(2.2f, 0.4f, 1.2f);
    glVertex3f(2.2f, 1.4f, 1.2f); glVertex3f(1.0f, 1.4f, 1.2f);
    glEnd();
    glDisable(GL_BLEND);
    glEnable(GL_LIGHTING);

    capture_frame(GL_BACK);
    glutSwapBuffers();
}

static void reshape(int width, int height)
{
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)width / (double)height, 1.0, 20.0);
}

int main(int argc, char **argv)
{
    static GLubyte checker[8][8][3];
    static const GLfloat fog_colour[4] = {0.5f, 0.5f, 0.55f, 1.0f};
    int i, j;
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(WIDTH, HEIGHT);
    glutCreateWindow("unsupported");
    glClearColor(0.5f, 0.5f, 0.55f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    for (i = 0; i < 8; i++)
        for (j = 0; j < 8; j++)
            checker[i][j][0] = checker[i][j][1] = checker[i][j][2] = (GLubyte)(((i + j) % 2) * 255);
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 4.0f);
    glFogf(GL_FOG_END, 10.0f);
    glFogfv(GL_FOG_COLOR, fog_colour);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
