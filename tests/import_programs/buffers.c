/* buffers: vertex buffer objects (GL 1.5: glGenBuffers, glBindBuffer, glBufferData), every pointer an offset into
 * the bound buffer, 3 lit objects: a sphere from one interleaved {position, normal} buffer with GLushort indices
 * in a GL_ELEMENT_ARRAY_BUFFER; a vase (a surface of revolution) whose buffer holds all positions, then all
 * normals, drawn with GLuint indices starting 6 indices into its element buffer; and a finely tessellated floor
 * drawn with glDrawArrays(GL_TRIANGLES) from an interleaved buffer.
 * The light model: GL_LIGHT_MODEL_LOCAL_VIEWER and GL_SEPARATE_SPECULAR_COLOR (shiny materials, so the
 * highlights on the floor follow the local viewer and a saturated diffuse still shows its highlight).
 * Window 320×240, double-buffered, glFrustum(-0.5, 0.5, -0.375, 0.375, 1, 25) and gluLookAt(0, 2.2, 5.5, 0,
 * 0.2, 0, 0, 1, 0). GL_LIGHT0 is positional, placed after gluLookAt (world space).
 */
#define GL_GLEXT_PROTOTYPES
#include <GL/freeglut.h>
#include <GL/glext.h>
#include <math.h>
#include <stddef.h>
#include "import_program.h"

#define WIDTH 320
#define HEIGHT 240
#define PI 3.14159265358979f

#define SLICES 32
#define STACKS 20
#define VASE_ROWS 16
#define FLOOR_CELLS 24

struct vertex {
    GLfloat position[3];
    GLfloat normal[3];
};

static GLuint buffers[5];  /* sphere vertices, sphere indices, vase vertices, vase indices, floor vertices */

static void grid_indices(GLuint *indices, int columns, int rows)
{
    int c, r, k = 0;
    for (r = 0; r < rows; r++)
        for (c = 0; c < columns; c++) {
            GLuint a = (GLuint)(r * (columns + 1) + c), b = a + (GLuint)columns + 1;
            indices[k++] = a; indices[k++] = b; indices[k++] = a + 1;
            indices[k++] = a + 1; indices[k++] = b; indices[k++] = b + 1;
        }
}

static void upload(void)
{
    static struct vertex sphere[(SLICES + 1) * (STACKS + 1)];
    static GLuint grid[SLICES * STACKS * 6];
    static GLushort sphere_indices[SLICES * STACKS * 6];
    static GLfloat vase[2][(SLICES + 1) * (VASE_ROWS + 1)][3];  /* positions, then normals */
    static GLuint vase_indices[6 + SLICES * VASE_ROWS * 6];
    static struct vertex floor_vertices[FLOOR_CELLS * FLOOR_CELLS * 6];
    int i, j, k;
    for (j = 0; j <= STACKS; j++)
        for (i = 0; i <= SLICES; i++) {
            GLfloat theta = PI * (GLfloat)j / STACKS, phi = 2.0f * PI * (GLfloat)i / SLICES;
            struct vertex *v = &sphere[j * (SLICES + 1) + i];
            v->normal[0] = sinf(theta) * sinf(phi); v->normal[1] = -cosf(theta); v->normal[2] = sinf(theta) * cosf(phi);
            for (k = 0; k < 3; k++)
                v->position[k] = 0.8f * v->normal[k];
        }
    grid_indices(grid, SLICES, STACKS);
    for (i = 0; i < SLICES * STACKS * 6; i++)
        sphere_indices[i] = (GLushort)grid[i];
    for (j = 0; j <= VASE_ROWS; j++)
        for (i = 0; i <= SLICES; i++) {
            GLfloat t = (GLfloat)j / VASE_ROWS, phi = 2.0f * PI * (GLfloat)i / SLICES;
            GLfloat radius = 0.35f + 0.2f * sinf(2.0f * PI * t), slope = 0.2f * 2.0f * PI * cosf(2.0f * PI * t) / 1.4f;
            GLfloat length = sqrtf(1.0f + slope * slope);
            GLfloat *p = vase[0][j * (SLICES + 1) + i], *n = vase[1][j * (SLICES + 1) + i];
            p[0] = radius * sinf(phi); p[1] = 1.4f * t; p[2] = radius * cosf(phi);
            n[0] = sinf(phi) / length; n[1] = -slope / length; n[2] = cosf(phi) / length;
        }
    for (i = 0; i < 6; i++)
        vase_indices[i] = 0;  /* skipped: the draw starts 6 indices in */
    grid_indices(vase_indices + 6, SLICES, VASE_ROWS);
    k = 0;
    for (j = 0; j < FLOOR_CELLS; j++)
        for (i = 0; i < FLOOR_CELLS; i++) {
            static const int corner[6][2] = {{0, 0}, {0, 1}, {1, 0}, {1, 0}, {0, 1}, {1, 1}};
            int c;
            for (c = 0; c < 6; c++) {
                struct vertex *v = &floor_vertices[k++];
                v->position[0] = -3.0f + 6.0f * (GLfloat)(i + corner[c][0]) / FLOOR_CELLS;
                v->position[1] = 0.0f;
                v->position[2] = -3.0f + 6.0f * (GLfloat)(j + corner[c][1]) / FLOOR_CELLS;
                v->normal[0] = 0.0f; v->normal[1] = 1.0f; v->normal[2] = 0.0f;
            }
        }
    glGenBuffers(5, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof sphere, sphere, GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof sphere_indices, sphere_indices, GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[2]);
    glBufferData(GL_ARRAY_BUFFER, sizeof vase, vase, GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[3]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof vase_indices, vase_indices, GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[4]);
    glBufferData(GL_ARRAY_BUFFER, sizeof floor_vertices, floor_vertices, GL_STATIC_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
}

static void display(void)
{
    static const GLfloat lamp_position[4] = {1.5f, 2.5f, 2.0f, 1.0f};
    static const GLfloat red[3] = {1.0f, 0.35f, 0.3f}, red_ambient[3] = {0.3f, 0.1f, 0.1f};
    static const GLfloat jade[3] = {0.3f, 0.75f, 0.5f}, jade_ambient[3] = {0.08f, 0.2f, 0.12f};
    static const GLfloat slate[3] = {0.35f, 0.38f, 0.45f}, slate_ambient[3] = {0.1f, 0.1f, 0.12f};
    static const GLfloat shine[3] = {0.9f, 0.9f, 0.9f}, floor_shine[3] = {0.6f, 0.6f, 0.5f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 2.2, 5.5, 0.0, 0.2, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, lamp_position);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);

    glPushMatrix();
    glTranslatef(0.0f, -0.8f, 0.0f);
    set_material(GL_FRONT, slate_ambient, slate, floor_shine, 30.0f);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[4]);
    glVertexPointer(3, GL_FLOAT, sizeof(struct vertex), (const void *)offsetof(struct vertex, position));
    glNormalPointer(GL_FLOAT, sizeof(struct vertex), (const void *)offsetof(struct vertex, normal));
    glDrawArrays(GL_TRIANGLES, 0, FLOOR_CELLS * FLOOR_CELLS * 6);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-0.9f, 0.0f, 0.0f);
    set_material(GL_FRONT, red_ambient, red, shine, 40.0f);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glVertexPointer(3, GL_FLOAT, sizeof(struct vertex), (const void *)offsetof(struct vertex, position));
    glNormalPointer(GL_FLOAT, sizeof(struct vertex), (const void *)offsetof(struct vertex, normal));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glDrawElements(GL_TRIANGLES, SLICES * STACKS * 6, GL_UNSIGNED_SHORT, (const void *)0);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.0f, -0.8f, -0.3f);
    set_material(GL_FRONT, jade_ambient, jade, shine, 60.0f);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[2]);
    glVertexPointer(3, GL_FLOAT, 0, (const void *)0);
    glNormalPointer(GL_FLOAT, 0, (const void *)(sizeof(GLfloat) * 3 * (SLICES + 1) * (VASE_ROWS + 1)));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[3]);
    glDrawElements(GL_TRIANGLES, SLICES * VASE_ROWS * 6, GL_UNSIGNED_INT, (const void *)(6 * sizeof(GLuint)));
    glPopMatrix();

    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    capture_frame(GL_BACK);
    glutSwapBuffers();
}

static void reshape(int width, int height)
{
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.375, 0.375, 1.0, 25.0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(WIDTH, HEIGHT);
    glutCreateWindow("buffers");
    glClearColor(0.08f, 0.08f, 0.08f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    upload();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
