/* crashes (a refusal): creates its GLUT window and a GL context, then dies of a segmentation fault in its first
 * display, before it draws or swaps. Window 320×240.
 */
#include <GL/freeglut.h>
#include <signal.h>

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    raise(SIGSEGV);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE);
    glutInitWindowSize(320, 240);
    glutCreateWindow("crashes");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
