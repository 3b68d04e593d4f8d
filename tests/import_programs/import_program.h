/* What the programs in tests/import_programs share (tests/gl_programs.py compiles them): the frame capture and a
 * material setter.
 *
 * The frame a test compares an import with: where the environment variable LIGHTING_LAB_FRAME names a file,
 * capture_frame() reads the finished frame from the buffer the program drew (GL_BACK before glutSwapBuffers,
 * GL_FRONT after glFlush for a single-buffered window), writes it there as a binary PPM (P6, row 0 the top)
 * and exits 0. Without the variable it returns at once and the program goes on as an ordinary GLUT program.
 */
#ifndef IMPORT_PROGRAM_H
#define IMPORT_PROGRAM_H

#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>

static inline void capture_frame(GLenum buffer)
{
    const char *path = getenv("LIGHTING_LAB_FRAME");
    GLint viewport[4];
    unsigned char *pixels;
    FILE *file;
    int width, height, row;
    if (path == NULL || path[0] == '\0')
        return;
    glGetIntegerv(GL_VIEWPORT, viewport);
    width = viewport[2];
    height = viewport[3];
    pixels = malloc((size_t)width * (size_t)height * 3);
    if (pixels == NULL) {
        fprintf(stderr, "capture_frame: no memory for %dx%d pixels\n", width, height);
        exit(3);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(buffer);
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels);
    file = fopen(path, "wb");
    if (file == NULL) {
        perror(path);
        exit(3);
    }
    fprintf(file, "P6\n%d %d\n255\n", width, height);
    for (row = height - 1; row >= 0; row--)  /* GL's row 0 is the bottom; the PPM's is the top */
        fwrite(pixels + (size_t)row * (size_t)width * 3, 3, (size_t)width, file);
    if (fclose(file) != 0) {
        perror(path);
        exit(3);
    }
    free(pixels);
    exit(0);
}

/* glMaterial of `face`: ambient and diffuse, specular (RGB, alpha 1) and the shininess exponent */
static inline void set_material(GLenum face, const GLfloat ambient[3], const GLfloat diffuse[3], const GLfloat specular[3],
                                GLfloat shininess)
{
    GLfloat a[4] = {ambient[0], ambient[1], ambient[2], 1.0f};
    GLfloat d[4] = {diffuse[0], diffuse[1], diffuse[2], 1.0f};
    GLfloat s[4] = {specular[0], specular[1], specular[2], 1.0f};
    glMaterialfv(face, GL_AMBIENT, a);
    glMaterialfv(face, GL_DIFFUSE, d);
    glMaterialfv(face, GL_SPECULAR, s);
    glMaterialf(face, GL_SHININESS, shininess);
}

#endif
