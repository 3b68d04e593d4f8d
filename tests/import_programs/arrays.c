/* arrays: client-side vertex arrays, 5 lit objects, each in its own glPushMatrix block with its own material:
 * glDrawArrays(GL_TRIANGLE_STRIP) of a wavy sheet; glDrawElements(GL_TRIANGLES) of a box with GLubyte indices,
 * of a sphere with GLushort indices and of a torus with GLuint indices; and a hexagonal pyramid drawn with
 * glDrawArrays(GL_TRIANGLES) from one interleaved array of {normal, position} structs (both pointers strided by
 * the struct's size). GL_NORMALIZE is on, and the box and the sphere are drawn under a non-uniform glScalef.
 * Window 400×300, double-buffered, gluPerspective(40, 4/3, 1, 30) and gluLookAt(0, 3, 9, 0, 0.3, 0, 0, 1, 0).
 * GL_LIGHT0 is positional, placed after gluLookAt (world space), GL_LIGHT1 a headlight under the identity.
 */
#include <GL/freeglut.h>
#include <math.h>
#include "import_program.h"

#define WIDTH 400
#define HEIGHT 300
#define PI 3.14159265358979f

#define SHEET_STEPS 20
static GLfloat sheet_positions[2 * (SHEET_STEPS + 1)][3], sheet_normals[2 * (SHEET_STEPS + 1)][3];

static const GLfloat box_positions[24][3] = {
    {-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}, {1, -1, -1}, {-1, -1, -1}, {-1, 1, -1}, {1, 1, -1},
    {1, -1, 1}, {1, -1, -1}, {1, 1, -1}, {1, 1, 1}, {-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1},
    {-1, 1, 1}, {1, 1, 1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}};
static const GLfloat box_normals[24][3] = {
    {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, -1}, {0, 0, -1}, {0, 0, -1}, {0, 0, -1},
    {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {-1, 0, 0}, {-1, 0, 0}, {-1, 0, 0},
    {0, 1, 0}, {0, 1, 0}, {0, 1, 0}, {0, 1, 0}, {0, -1, 0}, {0, -1, 0}, {0, -1, 0}, {0, -1, 0}};
static GLubyte box_indices[36];

#define SPHERE_SLICES 24
#define SPHERE_STACKS 16
static GLfloat sphere_vertices[(SPHERE_SLICES + 1) * (SPHERE_STACKS + 1)][3];  /* unit: positions and normals */
static GLushort sphere_indices[SPHERE_SLICES * SPHERE_STACKS * 6];

#define TORUS_SIDES 16
#define TORUS_RINGS 32
static GLfloat torus_positions[(TORUS_SIDES + 1) * (TORUS_RINGS + 1)][3];
static GLfloat torus_normals[(TORUS_SIDES + 1) * (TORUS_RINGS + 1)][3];
static GLuint torus_indices[TORUS_SIDES * TORUS_RINGS * 6];

struct pyramid_vertex {
    GLfloat normal[3];
    GLfloat position[3];
};
static struct pyramid_vertex pyramid[6 * 3];

/* the two triangles of each cell of a (columns + 1) × (rows + 1) grid of vertices, counter-clockwise */
#define GRID_INDICES(indices, columns, rows)                                         \
    do {                                                                             \
        int c_, r_, k_ = 0;                                                          \
        for (r_ = 0; r_ < (rows); r_++)                                              \
            for (c_ = 0; c_ < (columns); c_++) {                                     \
                int a_ = r_ * ((columns) + 1) + c_, b_ = a_ + (columns) + 1;         \
                (indices)[k_++] = a_; (indices)[k_++] = b_; (indices)[k_++] = a_ + 1; \
                (indices)[k_++] = a_ + 1; (indices)[k_++] = b_; (indices)[k_++] = b_ + 1; \
            }                                                                        \
    } while (0)

static void build(void)
{
    int i, j;
    for (i = 0; i <= SHEET_STEPS; i++) {
        GLfloat x = -1.5f + 3.0f * (GLfloat)i / SHEET_STEPS, slope = 0.3f * 3.0f * cosf(3.0f * x);
        GLfloat length = sqrtf(1.0f + slope * slope);
        for (j = 0; j < 2; j++) {
            GLfloat *p = sheet_positions[2 * i + j], *n = sheet_normals[2 * i + j];
            p[0] = x; p[1] = j == 0 ? 0.5f : -0.5f; p[2] = 0.3f * sinf(3.0f * x);
            n[0] = -slope / length; n[1] = 0.0f; n[2] = 1.0f / length;
        }
    }
    for (i = 0; i < 6; i++) {
        static const GLubyte quad[6] = {0, 1, 2, 0, 2, 3};
        for (j = 0; j < 6; j++)
            box_indices[6 * i + j] = (GLubyte)(4 * i + quad[j]);
    }
    for (j = 0; j <= SPHERE_STACKS; j++)
        for (i = 0; i <= SPHERE_SLICES; i++) {
            GLfloat theta = PI * (GLfloat)j / SPHERE_STACKS, phi = 2.0f * PI * (GLfloat)i / SPHERE_SLICES;
            GLfloat *v = sphere_vertices[j * (SPHERE_SLICES + 1) + i];
            v[0] = sinf(theta) * sinf(phi); v[1] = -cosf(theta); v[2] = sinf(theta) * cosf(phi);
        }
    GRID_INDICES(sphere_indices, SPHERE_SLICES, SPHERE_STACKS);
    for (j = 0; j <= TORUS_RINGS; j++)
        for (i = 0; i <= TORUS_SIDES; i++) {
            GLfloat u = 2.0f * PI * (GLfloat)j / TORUS_RINGS, v = 2.0f * PI * (GLfloat)i / TORUS_SIDES;
            GLfloat *p = torus_positions[j * (TORUS_SIDES + 1) + i], *n = torus_normals[j * (TORUS_SIDES + 1) + i];
            n[0] = cosf(v) * cosf(u); n[1] = cosf(v) * sinf(u); n[2] = sinf(v);
            p[0] = (0.7f + 0.25f * cosf(v)) * cosf(u); p[1] = (0.7f + 0.25f * cosf(v)) * sinf(u);
            p[2] = 0.25f * sinf(v);
        }
    GRID_INDICES(torus_indices, TORUS_SIDES, TORUS_RINGS);
    for (i = 0; i < 6; i++) {
        GLfloat a = PI / 3.0f * (GLfloat)i, b = PI / 3.0f * (GLfloat)(i + 1), m = 0.5f * (a + b);
        struct pyramid_vertex *t = &pyramid[3 * i];
        GLfloat nx = 1.2f * cosf(m), ny = 0.8f, nz = -1.2f * sinf(m);  /* the face's normal, not unit */
        for (j = 0; j < 3; j++) {
            t[j].normal[0] = nx; t[j].normal[1] = ny; t[j].normal[2] = nz;
        }
        t[0].position[0] = 0.0f; t[0].position[1] = 1.2f; t[0].position[2] = 0.0f;
        t[1].position[0] = 0.8f * cosf(a); t[1].position[1] = 0.0f; t[1].position[2] = -0.8f * sinf(a);
        t[2].position[0] = 0.8f * cosf(b); t[2].position[1] = 0.0f; t[2].position[2] = -0.8f * sinf(b);
    }
}

static void display(void)
{
    static const GLfloat lamp_position[4] = {-3.0f, 5.0f, 4.0f, 1.0f};
    static const GLfloat headlight_position[4] = {0.0f, 0.0f, 1.0f, 0.0f};
    static const GLfloat rose[3] = {0.8f, 0.3f, 0.4f}, rose_ambient[3] = {0.2f, 0.07f, 0.1f};
    static const GLfloat lime[3] = {0.5f, 0.8f, 0.2f}, lime_ambient[3] = {0.1f, 0.2f, 0.05f};
    static const GLfloat sky[3] = {0.3f, 0.6f, 0.9f}, sky_ambient[3] = {0.07f, 0.15f, 0.22f};
    static const GLfloat copper[3] = {0.7f, 0.35f, 0.12f}, copper_ambient[3] = {0.2f, 0.08f, 0.03f};
    static const GLfloat sand[3] = {0.85f, 0.8f, 0.55f}, sand_ambient[3] = {0.2f, 0.2f, 0.14f};
    static const GLfloat shine[3] = {0.6f, 0.6f, 0.6f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT1, GL_POSITION, headlight_position);
    gluLookAt(0.0, 3.0, 9.0, 0.0, 0.3, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, lamp_position);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);

    glPushMatrix();
    glTranslatef(-2.4f, 1.6f, 0.0f);
    set_material(GL_FRONT, rose_ambient, rose, shine, 30.0f);
    glVertexPointer(3, GL_FLOAT, 0, sheet_positions);
    glNormalPointer(GL_FLOAT, 0, sheet_normals);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 2 * (SHEET_STEPS + 1));
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.6f, 1.6f, 0.0f);
    glRotatef(25.0f, 1.0f, 1.0f, 0.0f);
    glScalef(0.9f, 0.4f, 0.6f);
    set_material(GL_FRONT, lime_ambient, lime, shine, 20.0f);
    glVertexPointer(3, GL_FLOAT, 0, box_positions);
    glNormalPointer(GL_FLOAT, 0, box_normals);
    glDrawElements(GL_TRIANGLES, 36, GL_UNSIGNED_BYTE, box_indices);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(2.9f, 1.3f, 0.0f);
    glRotatef(-30.0f, 0.0f, 0.0f, 1.0f);
    glScalef(0.6f, 1.1f, 0.6f);
    set_material(GL_FRONT, sky_ambient, sky, shine, 60.0f);
    glVertexPointer(3, GL_FLOAT, 0, sphere_vertices);
    glNormalPointer(GL_FLOAT, 0, sphere_vertices);
    glDrawElements(GL_TRIANGLES, SPHERE_SLICES * SPHERE_STACKS * 6, GL_UNSIGNED_SHORT, sphere_indices);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-1.5f, -1.0f, 0.5f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    set_material(GL_FRONT, copper_ambient, copper, shine, 40.0f);
    glVertexPointer(3, GL_FLOAT, 0, torus_positions);
    glNormalPointer(GL_FLOAT, 0, torus_normals);
    glDrawElements(GL_TRIANGLES, TORUS_SIDES * TORUS_RINGS * 6, GL_UNSIGNED_INT, torus_indices);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.8f, -1.6f, 0.8f);
    glRotatef(15.0f, 0.0f, 1.0f, 0.0f);
    set_material(GL_FRONT, sand_ambient, sand, shine, 15.0f);
    glVertexPointer(3, GL_FLOAT, sizeof(struct pyramid_vertex), pyramid[0].position);
    glNormalPointer(GL_FLOAT, sizeof(struct pyramid_vertex), pyramid[0].normal);
    glDrawArrays(GL_TRIANGLES, 0, 6 * 3);
    glPopMatrix();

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
    gluPerspective(40.0, (double)width / (double)height, 1.0, 30.0);
}

int main(int argc, char **argv)
{
    static const GLfloat headlight[4] = {0.3f, 0.3f, 0.3f, 1.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(WIDTH, HEIGHT);
    glutCreateWindow("arrays");
    glClearColor(0.15f, 0.15f, 0.18f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, headlight);
    glEnable(GL_NORMALIZE);
    build();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
