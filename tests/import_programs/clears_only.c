/* clears_only (a refusal): a GLUT program whose frame draws nothing: it clears and swaps.
 * Window 320×240, double-buffered.
 */
#include <GL/freeglut.h>

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("clears_only");
    glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
