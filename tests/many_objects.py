"""Scenes of several objects for the export tests, as programs draw them: the Red Book's scene.c and teapots.c
with their own numbers (mesa-demos src/redbook/scene.c and teapots.c), and one that reaches what those do not
(GLU quadrics, a wire GLUT shape, a mesh file, glFrustum and a view matrix, ColorMaterial, two-sided lighting).
A helper module for tests, not a test file."""

from __future__ import annotations

from app.core.camera import rotation_matrix
from app.core.model import Material, Scene, SceneObject, Shape, Step, opengl_defaults, shape_call
from tests.conftest import PRESETS

# teapots.c's renderTeapot calls: x, y, a_cm, d_cm, s_cm (RGB) and the shininess it multiplies by 128
TEAPOTS = (
    (2.0, 17.0, (0.0215, 0.1745, 0.0215), (0.07568, 0.61424, 0.07568), (0.633, 0.727811, 0.633), 0.6),
    (2.0, 14.0, (0.135, 0.2225, 0.1575), (0.54, 0.89, 0.63), (0.316228, 0.316228, 0.316228), 0.1),
    (2.0, 11.0, (0.05375, 0.05, 0.06625), (0.18275, 0.17, 0.22525), (0.332741, 0.328634, 0.346435), 0.3),
    (2.0, 8.0, (0.25, 0.20725, 0.20725), (1.0, 0.829, 0.829), (0.296648, 0.296648, 0.296648), 0.088),
    (2.0, 5.0, (0.1745, 0.01175, 0.01175), (0.61424, 0.04136, 0.04136), (0.727811, 0.626959, 0.626959), 0.6),
    (2.0, 2.0, (0.1, 0.18725, 0.1745), (0.396, 0.74151, 0.69102), (0.297254, 0.30829, 0.306678), 0.1),
    (6.0, 17.0, (0.329412, 0.223529, 0.027451), (0.780392, 0.568627, 0.113725), (0.992157, 0.941176, 0.807843),
     0.21794872),
    (6.0, 14.0, (0.2125, 0.1275, 0.054), (0.714, 0.4284, 0.18144), (0.393548, 0.271906, 0.166721), 0.2),
    (6.0, 11.0, (0.25, 0.25, 0.25), (0.4, 0.4, 0.4), (0.774597, 0.774597, 0.774597), 0.6),
    (6.0, 8.0, (0.19125, 0.0735, 0.0225), (0.7038, 0.27048, 0.0828), (0.256777, 0.137622, 0.086014), 0.1),
    (6.0, 5.0, (0.24725, 0.1995, 0.0745), (0.75164, 0.60648, 0.22648), (0.628281, 0.555802, 0.366065), 0.4),
    (6.0, 2.0, (0.19225, 0.19225, 0.19225), (0.50754, 0.50754, 0.50754), (0.508273, 0.508273, 0.508273), 0.4),
    (10.0, 17.0, (0.0, 0.0, 0.0), (0.01, 0.01, 0.01), (0.50, 0.50, 0.50), 0.25),
    (10.0, 14.0, (0.0, 0.1, 0.06), (0.0, 0.50980392, 0.50980392), (0.50196078, 0.50196078, 0.50196078), 0.25),
    (10.0, 11.0, (0.0, 0.0, 0.0), (0.1, 0.35, 0.1), (0.45, 0.55, 0.45), 0.25),
    (10.0, 8.0, (0.0, 0.0, 0.0), (0.5, 0.0, 0.0), (0.7, 0.6, 0.6), 0.25),
    (10.0, 5.0, (0.0, 0.0, 0.0), (0.55, 0.55, 0.55), (0.70, 0.70, 0.70), 0.25),
    (10.0, 2.0, (0.0, 0.0, 0.0), (0.5, 0.5, 0.0), (0.60, 0.60, 0.50), 0.25),
    (14.0, 17.0, (0.02, 0.02, 0.02), (0.01, 0.01, 0.01), (0.4, 0.4, 0.4), 0.078125),
    (14.0, 14.0, (0.0, 0.05, 0.05), (0.4, 0.5, 0.5), (0.04, 0.7, 0.7), 0.078125),
    (14.0, 11.0, (0.0, 0.05, 0.0), (0.4, 0.5, 0.4), (0.04, 0.7, 0.04), 0.078125),
    (14.0, 8.0, (0.05, 0.0, 0.0), (0.5, 0.4, 0.4), (0.7, 0.04, 0.04), 0.078125),
    (14.0, 5.0, (0.05, 0.05, 0.05), (0.5, 0.5, 0.5), (0.7, 0.7, 0.7), 0.078125),
    (14.0, 2.0, (0.05, 0.05, 0.0), (0.5, 0.5, 0.4), (0.7, 0.7, 0.04), 0.078125),
)


def _gl_matrix(matrix: object) -> list[float]:
    """A (4, 4) matrix as glLoadMatrix's 16 numbers, column by column."""
    import numpy as np

    return [float(v) for v in np.asarray(matrix).T.reshape(-1)]


def red_book_scene(size: tuple[int, int]) -> Scene:
    """scene.c for a window of `size`: its reshape's glOrtho (the branch for that shape), its one light placed in
    myinit under the identity (eye space, (1, 1, 1, 0)), GL's default grey material, and its display's
    glRotatef(20, 1, 0, 0) around all three objects, here the view matrix; black, as glClear leaves it."""
    width, height = size
    scene = opengl_defaults()
    scene.name = "scene.c"
    camera = scene.camera
    camera.projection = "ortho"
    if width <= height:
        camera.left, camera.right, camera.bottom, camera.top = -2.5, 2.5, -2.5 * height / width, 2.5 * height / width
    else:
        camera.left, camera.right, camera.bottom, camera.top = -2.5 * width / height, 2.5 * width / height, -2.5, 2.5
    camera.near, camera.far = -10.0, 10.0
    camera.view_matrix = _gl_matrix(rotation_matrix(20.0, [1.0, 0.0, 0.0]))
    camera.viewport = [width, height]
    scene.view.shading, scene.view.background = "per_vertex", [0.0, 0.0, 0.0]
    scene.lights[0].position = [1.0, 1.0, 1.0, 0.0]
    torus = SceneObject(name="torus", shape=shape_call("glutSolidTorus", inner_radius=0.275, outer_radius=0.85,
                                                       sides=15, rings=15))
    torus.transform.steps = [Step("translate", [-0.75, 0.5, 0.0]), Step("rotate", [90.0, 1.0, 0.0, 0.0])]
    cone = SceneObject(name="cone", shape=shape_call("glutSolidCone", base=1.0, height=2.0, slices=15, stacks=15))
    cone.transform.steps = [Step("translate", [-0.75, -0.5, 0.0]), Step("rotate", [270.0, 1.0, 0.0, 0.0])]
    sphere = SceneObject(name="sphere", shape=shape_call("glutSolidSphere", radius=1.0, slices=15, stacks=15))
    sphere.transform.steps = [Step("translate", [0.75, 0.0, -1.0])]
    for item in (torus, cone, sphere):
        item.transform.normals = "none"  # scene.c enables neither GL_NORMALIZE nor GL_RESCALE_NORMAL
    scene.objects = [torus, cone, sphere]
    return scene


def red_book_teapots(size: tuple[int, int]) -> Scene:
    """teapots.c for a window of `size`: 24 glutSolidTeapot(1.0) with its materials, glOrtho(0, 16, 0, 18·h/w,
    -10, 10) (or its other branch), glFrontFace(GL_CW), GL_NORMALIZE, its light (0, 3, 3, 0) in eye space."""
    width, height = size
    scene = opengl_defaults()
    scene.name = "teapots.c"
    camera = scene.camera
    camera.projection = "ortho"
    camera.left, camera.bottom, camera.near, camera.far = 0.0, 0.0, -10.0, 10.0
    camera.right, camera.top = (16.0, 18.0 * height / width) if width <= height else (16.0 * width / height, 18.0)
    camera.eye, camera.target = [0.0, 0.0, 0.0], [0.0, 0.0, -1.0]  # the identity: teapots.c loads no view
    camera.viewport = [width, height]
    scene.view.shading, scene.view.background = "per_vertex", [0.0, 0.0, 0.0]
    scene.lights[0].position = [0.0, 3.0, 3.0, 0.0]
    scene.objects = []
    for x, y, ambient, diffuse, specular, shine in TEAPOTS:
        teapot = SceneObject(shape=shape_call("glutSolidTeapot", size=1.0))
        teapot.material.front = Material([0.0, 0.0, 0.0, 1.0], [*ambient, 1.0], [*diffuse, 1.0], [*specular, 1.0],
                                         shine * 128.0)
        teapot.transform.steps = [Step("translate", [x, y, 0.0])]
        teapot.faces.front_face = "cw"
        scene.objects.append(teapot)
    return scene


def many_kinds(size: tuple[int, int]) -> Scene:
    """What scene.c and teapots.c do not reach: GLU's sphere, cylinder and disk (the quadric made once), an
    unlit glutWireCube, a mesh file's two parts, an app shape with a vertex-colour checker its ColorMaterial
    tracks and a glMultMatrix shear, a gradient on a GLUT shape (drawn from arrays), two-sided lighting with back
    materials, culling, glFrustum and a view matrix with a world-space light, an object without a material of its
    own."""
    scene = opengl_defaults()
    scene.name = "many kinds"
    scene.folder = str(PRESETS)
    camera = scene.camera
    camera.projection = "frustum"
    camera.left, camera.right, camera.bottom, camera.top, camera.near, camera.far = -0.6, 0.6, -0.45, 0.45, 1.0, 20.0
    view = rotation_matrix(15.0, [1.0, 0.0, 0.0]) @ rotation_matrix(-20.0, [0.0, 1.0, 0.0])
    view[:3, 3] = [0.0, -0.2, -6.0]
    camera.view_matrix = _gl_matrix(view)
    scene.view.shading = "per_vertex"
    scene.light_model.two_side = True
    scene.lights[0].position = [0.5, 1.0, 1.0, 0.0]
    scene.lights[1].enabled, scene.lights[1].space = True, "world"
    scene.lights[1].position, scene.lights[1].diffuse = [-2.0, 2.0, 1.0, 1.0], [0.5, 0.4, 0.9, 1.0]
    sphere = SceneObject(name="glu sphere", shape=shape_call("gluSphere", radius=0.7, slices=20, stacks=14))
    sphere.material.front.diffuse, sphere.material.front.specular = [0.9, 0.3, 0.2, 1.0], [0.6, 0.6, 0.6, 1.0]
    sphere.material.front.shininess = 40.0
    sphere.transform.steps = [Step("translate", [-1.6, 0.6, 0.0])]
    cylinder = SceneObject(shape=shape_call("gluCylinder", base=0.5, top=0.2, height=1.2, slices=18, stacks=4))
    cylinder.material.back.diffuse = [0.2, 0.8, 0.3, 1.0]  # its inside, two-sided
    cylinder.transform.steps = [Step("translate", [0.0, 0.7, 0.0]), Step("rotate", [-70.0, 1.0, 0.0, 0.0])]
    disk = SceneObject(shape=shape_call("gluDisk", inner=0.2, outer=0.6, slices=16, loops=3))  # its material
    disk.transform.steps = [Step("translate", [1.5, 0.7, 0.0]), Step("scale", [1.2, 1.2, 1.2])]  # is the cylinder's
    disk.transform.normals = "rescale_normal"
    wire = SceneObject(shape=shape_call("glutWireCube", size=0.8), lighting=False)
    wire.vertex_color.color = [1.0, 0.9, 0.2, 1.0]
    wire.transform.steps = [Step("translate", [-1.6, -0.9, 0.0])]
    gold = SceneObject(shape=Shape("mesh_file", path="meshes/octahedron.obj", part="gold"))
    plastic = SceneObject(shape=Shape("mesh_file", path="meshes/octahedron.obj", part="plastic"))
    gold.material.front.diffuse, plastic.material.front.diffuse = [0.75, 0.6, 0.2, 1.0], [0.1, 0.35, 0.1, 1.0]
    for part in (gold, plastic):
        part.transform.steps = [Step("translate", [0.0, -0.9, 0.0])]
        part.transform.scale = [0.7, 0.7, 0.7]
    checker = SceneObject(shape=Shape("cube", 8))
    checker.color_material.enabled, checker.color_material.face = True, "front"
    checker.vertex_color.pattern = "checker"
    checker.vertex_color.color, checker.vertex_color.second_color = [0.9, 0.2, 0.1, 1.0], [0.1, 0.3, 0.9, 1.0]
    shear = [1.0, 0.0, 0.0, 0.0, 0.3, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0]  # x += 0.3 y
    checker.transform.steps = [Step("translate", [1.5, -0.9, 0.0]), Step("matrix", shear)]
    checker.transform.rotation_axis, checker.transform.rotation_deg = [1.0, 1.0, 0.0], 30.0
    checker.transform.scale = [0.5, 0.5, 0.5]
    checker.faces.cull_face = "back"
    gradient = SceneObject(shape=shape_call("glutSolidTorus", inner_radius=0.12, outer_radius=0.35, sides=10,
                                            rings=16), lighting=False)
    gradient.vertex_color.pattern = "gradient"
    gradient.vertex_color.color, gradient.vertex_color.second_color = [0.0, 1.0, 1.0, 1.0], [1.0, 0.0, 1.0, 1.0]
    gradient.transform.steps = [Step("translate", [0.0, 1.7, 0.0])]
    scene.objects = [sphere, cylinder, disk, wire, gold, plastic, checker, gradient]
    return scene
