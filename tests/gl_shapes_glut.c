/* What freeglut's shape calls send to GL, read back through GL_FEEDBACK, for tests/test_gl_shapes.py.
 *
 * Usage: gl_shapes_glut "glutSolidSphere 1 15 15" "glutWireCube 1" …  (under an X display)
 * Each call is drawn twice in feedback mode (GL_4D_COLOR_TEXTURE), under identity matrices (the projection
 * scaled by 1/256, so nothing is clipped): first with GL_OBJECT_LINEAR texture generation, whose (s, t, r) are
 * then each vertex's object-space position, exactly; then with GL_NORMAL_MAP, whose (s, t, r) are its normal as
 * sent (no GL_NORMALIZE, identity modelview: exact). For each pass stdout gets five GLints (the floats written,
 * GL_VERTEX_ARRAY and GL_NORMAL_ARRAY enabled after the call though both were enabled before it, GL_FRONT_FACE
 * after it, glGetError) and then the feedback floats.
 */
#include <GL/freeglut.h>
#include <stdio.h>
#include <string.h>

#define FEEDBACK_FLOATS (1 << 23)
static GLfloat feedback[FEEDBACK_FLOATS];

static int draw(const char *call, const double *a)
{
    if (!strcmp(call, "glutSolidSphere")) glutSolidSphere(a[0], (GLint)a[1], (GLint)a[2]);
    else if (!strcmp(call, "glutWireSphere")) glutWireSphere(a[0], (GLint)a[1], (GLint)a[2]);
    else if (!strcmp(call, "glutSolidTorus")) glutSolidTorus(a[0], a[1], (GLint)a[2], (GLint)a[3]);
    else if (!strcmp(call, "glutWireTorus")) glutWireTorus(a[0], a[1], (GLint)a[2], (GLint)a[3]);
    else if (!strcmp(call, "glutSolidCone")) glutSolidCone(a[0], a[1], (GLint)a[2], (GLint)a[3]);
    else if (!strcmp(call, "glutWireCone")) glutWireCone(a[0], a[1], (GLint)a[2], (GLint)a[3]);
    else if (!strcmp(call, "glutSolidCube")) glutSolidCube(a[0]);
    else if (!strcmp(call, "glutWireCube")) glutWireCube(a[0]);
    else if (!strcmp(call, "glutSolidTeapot")) glutSolidTeapot(a[0]);
    else if (!strcmp(call, "glutWireTeapot")) glutWireTeapot(a[0]);
    else return 0;
    return 1;
}

static void generate(GLenum mode)
{
    static const GLfloat planes[3][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
    static const GLenum coordinates[3] = {GL_S, GL_T, GL_R};
    int k;
    for (k = 0; k < 3; k++) {
        glTexGeni(coordinates[k], GL_TEXTURE_GEN_MODE, (GLint)mode);
        glTexGenfv(coordinates[k], GL_OBJECT_PLANE, planes[k]);
    }
}

int main(int argc, char **argv)
{
    static const GLubyte white[4] = {255, 255, 255, 255};
    GLuint texture;
    int i, pass;
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGBA);
    glutInitWindowSize(64, 64);
    glutCreateWindow("gl_shapes");
    /* texture coordinates reach the feedback only while a texture is enabled */
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
    glEnable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glDisable(GL_LIGHTING);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glScalef(1.0f / 256, 1.0f / 256, 1.0f / 256);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (i = 1; i < argc; i++) {
        char call[64];
        double a[4] = {0, 0, 0, 0};
        if (sscanf(argv[i], "%63s %lf %lf %lf %lf", call, &a[0], &a[1], &a[2], &a[3]) < 2) {
            fprintf(stderr, "cannot read the call \"%s\"\n", argv[i]);
            return 2;
        }
        for (pass = 0; pass < 2; pass++) {
            GLint state[5];
            generate(pass == 0 ? GL_OBJECT_LINEAR : GL_NORMAL_MAP);
            glEnableClientState(GL_VERTEX_ARRAY);
            glEnableClientState(GL_NORMAL_ARRAY);
            glFrontFace(GL_CCW);
            glFeedbackBuffer(FEEDBACK_FLOATS, GL_4D_COLOR_TEXTURE, feedback);
            glRenderMode(GL_FEEDBACK);
            if (!draw(call, a)) {
                fprintf(stderr, "unknown call %s\n", call);
                return 2;
            }
            state[0] = glRenderMode(GL_RENDER);
            state[1] = glIsEnabled(GL_VERTEX_ARRAY);
            state[2] = glIsEnabled(GL_NORMAL_ARRAY);
            glGetIntegerv(GL_FRONT_FACE, &state[3]);
            state[4] = (GLint)glGetError();
            fwrite(state, sizeof state[0], 5, stdout);
            if (state[0] > 0) fwrite(feedback, sizeof feedback[0], (size_t)state[0], stdout);
        }
    }
    return 0;
}
