"""Hypothesis strategies for the whole legal parameter space of a scene (app.model's rules).

A helper module for tests, not a test file. Numbers range over everything the rules allow, ±1e6
(app.model.MAX_MAGNITUDE) included; each draw is checked with the model's own rules (and repaired or
filtered), so a strategy and the rules cannot drift apart.
"""

from __future__ import annotations

from hypothesis import assume
from hypothesis import strategies as st

from app.core.model import (
    COLOR_CONTROLS,
    COLOR_MATERIAL_FACES,
    COLOR_MATERIAL_MODES,
    CULL_FACES,
    FOV_MIN_DEG,
    FRONT_FACES,
    MAX_LIGHTS,
    MAX_MAGNITUDE,
    NORMAL_RULES,
    OBJECTS,
    PROJECTIONS,
    SCALE_RANGE,
    SHADINGS,
    SHAPE_CALLS,
    SPACES,
    TERM_NAMES,
    Camera,
    ColorMaterial,
    Faces,
    Light,
    LightModel,
    Material,
    Materials,
    Scene,
    SceneObject,
    Shape,
    Step,
    Terms,
    Transform,
    VertexColor,
    View,
    check_attenuation,
    check_direction,
    check_position,
    check_up,
    scene_problem,
    shape_call,
    shape_problem,
    vertex_color_patterns,
)

# Any legal number, with the small values and exact zeros lessons use drawn often.
legal = st.one_of(
    st.floats(min_value=-MAX_MAGNITUDE, max_value=MAX_MAGNITUDE, allow_nan=False, allow_infinity=False),
    st.floats(min_value=-4.0, max_value=4.0),
    st.sampled_from([0.0, -0.0, 1.0, -1.0, 0.5]),
)
colours = st.lists(legal, min_size=4, max_size=4)
coordinates = st.one_of(st.floats(min_value=-1e3, max_value=1e3, allow_nan=False),
                        st.sampled_from([1e-300, -1e-300, 5e-324]))
attenuation_factor = st.one_of(st.floats(min_value=0.0, max_value=MAX_MAGNITUDE), st.sampled_from([0.0, 1.0]))


@st.composite
def positions(draw: st.DrawFn) -> list[float]:
    """P_pli: directional (w = 0), at a point (w = 1), or any legal homogeneous 4-vector."""
    xyz = draw(st.lists(legal, min_size=3, max_size=3))
    w = draw(st.one_of(st.just(0.0), st.just(1.0), legal))
    if check_position([*xyz, w]) is not None:  # (0, 0, 0, 0), or a point xyz/w beyond ±1e6: repaired, not
        xyz, w = (xyz if any(xyz) else [0.0, 0.0, 1.0]), (w if w == 0.0 else 1.0)  # filtered, so draws stay cheap
    return [*xyz, w]


@st.composite
def lights(draw: st.DrawFn) -> Light:
    factors = draw(st.lists(attenuation_factor, min_size=3, max_size=3))
    if check_attenuation(*factors) is not None:  # all three 0
        factors[0] = 1.0
    direction = draw(st.lists(legal, min_size=3, max_size=3))
    if not any(direction):
        direction = [0.0, 0.0, -1.0]
    return Light(
        enabled=draw(st.booleans()),
        space=draw(st.sampled_from(SPACES)),
        position=draw(positions()),
        ambient=draw(colours), diffuse=draw(colours), specular=draw(colours),
        spot_direction=direction,
        spot_exponent=draw(st.one_of(st.floats(min_value=0.0, max_value=128.0), st.just(0.0))),
        spot_cutoff=draw(st.one_of(st.just(180.0), st.just(90.0), st.floats(min_value=0.0, max_value=90.0))),
        constant_attenuation=factors[0], linear_attenuation=factors[1], quadratic_attenuation=factors[2],
    )


def materials(draw: st.DrawFn) -> Material:
    return Material(draw(colours), draw(colours), draw(colours), draw(colours),
                    draw(st.one_of(st.floats(min_value=0.0, max_value=128.0), st.just(0.0))))


@st.composite
def cameras(draw: st.DrawFn) -> Camera:
    eye, target, up = (draw(st.lists(coordinates, min_size=3, max_size=3)) for _ in range(3))
    assume(eye != target and any(v != 0.0 for v in up))
    assume(check_up(eye, target, up) is None)
    near = draw(st.floats(min_value=0.0, max_value=MAX_MAGNITUDE / 2, exclude_min=True))
    far = draw(st.floats(min_value=near, max_value=MAX_MAGNITUDE, exclude_min=True))
    fov = draw(st.floats(min_value=FOV_MIN_DEG, max_value=180.0, exclude_max=True))
    return Camera(eye, target, up, fov, near, far)


scale_factors = st.one_of(st.floats(min_value=SCALE_RANGE[0], max_value=SCALE_RANGE[1]),
                          st.floats(min_value=0.5, max_value=2.0), st.sampled_from([1.0, 2.0, 0.5]))


@st.composite
def transforms(draw: st.DrawFn) -> Transform:
    scale = [draw(scale_factors) * draw(st.sampled_from([1.0, 1.0, -1.0])) for _ in range(3)]
    axis = draw(st.lists(legal, min_size=3, max_size=3))
    assume(check_direction(axis) is None)
    return Transform(scale=scale, rotation_axis=axis, rotation_deg=draw(st.one_of(legal, st.floats(-360.0, 360.0))),
                     normals=draw(st.sampled_from(NORMAL_RULES)))


@st.composite
def scenes(draw: st.DrawFn) -> Scene:
    """Scenes of one object with one of the app's shapes and a look-at, perspective camera: what preset versions
    1–3 hold."""
    return Scene(
        name=draw(st.text(max_size=30)),
        notes=draw(st.text(max_size=100)),
        light_model=LightModel(draw(colours), draw(st.booleans()), draw(st.booleans()),
                               draw(st.sampled_from(COLOR_CONTROLS))),
        lights=[draw(lights()) for _ in range(MAX_LIGHTS)],
        terms=Terms(*(draw(st.booleans()) for _ in TERM_NAMES)),
        view=View(draw(st.sampled_from(SHADINGS)), draw(st.lists(legal, min_size=3, max_size=3))),
        camera=draw(cameras()),
        objects=[draw(scene_objects(version_3=True))],
    )


@st.composite
def scene_objects(draw: st.DrawFn, version_3: bool = False) -> SceneObject:
    """One object; with version_3, one that preset version 3 holds (no name, steps or GL call, lit)."""
    if version_3:
        shape = Shape(kind=draw(st.sampled_from(OBJECTS)), tessellation=draw(st.integers(min_value=4, max_value=256)))
    else:
        shape = draw(shapes())
    transform = draw(transforms())
    if not version_3:
        transform.steps = draw(st.lists(steps(), max_size=4))
    lighting = bool(version_3 or not shape.is_wire)
    return SceneObject(
        name="" if version_3 else draw(st.text(max_size=12)),
        shape=shape,
        material=Materials(materials(draw), materials(draw)),
        color_material=ColorMaterial(draw(st.booleans()), draw(st.sampled_from(COLOR_MATERIAL_FACES)),
                                     draw(st.sampled_from(COLOR_MATERIAL_MODES))),
        vertex_color=VertexColor(draw(st.sampled_from(vertex_color_patterns(shape))), draw(colours), draw(colours)),
        transform=transform,
        faces=Faces(draw(st.sampled_from(FRONT_FACES)), draw(st.sampled_from(CULL_FACES))),
        lighting=lighting if version_3 or shape.is_wire else draw(st.booleans()),
    )


@st.composite
def shapes(draw: st.DrawFn) -> Shape:
    kind = draw(st.sampled_from([*OBJECTS, *SHAPE_CALLS]))
    if kind in OBJECTS:
        return Shape(kind=kind, tessellation=draw(st.integers(min_value=4, max_value=256)))
    arguments: dict[str, float] = {}
    for parameter in SHAPE_CALLS[kind]:
        if parameter.integer:
            arguments[parameter.name] = float(draw(st.integers(int(parameter.low), int(parameter.high))))
        else:
            arguments[parameter.name] = draw(st.floats(parameter.low, parameter.high, exclude_min=parameter.above_low))
    shape = shape_call(kind, **arguments)
    assume(shape_problem(shape) is None)
    return shape


@st.composite
def steps(draw: st.DrawFn) -> Step:
    call = draw(st.sampled_from(["translate", "rotate", "scale"]))
    if call == "translate":
        return Step(call, draw(st.lists(legal, min_size=3, max_size=3)))
    if call == "scale":
        return Step(call, [draw(scale_factors) for _ in range(3)])
    axis = draw(st.lists(legal, min_size=3, max_size=3))
    assume(check_direction(axis) is None)
    return Step(call, [draw(st.floats(-360.0, 360.0)), *axis])


@st.composite
def scenes_4(draw: st.DrawFn) -> Scene:
    """Scenes only preset version 4 holds: several objects, GL calls' shapes, steps, any projection."""
    scene = draw(scenes())
    scene.objects = draw(st.lists(scene_objects(), min_size=1, max_size=5))
    camera = scene.camera
    camera.projection = draw(st.sampled_from(PROJECTIONS))
    if camera.projection != "perspective":
        camera.fov_y_deg = Camera().fov_y_deg  # a file keeps only the numbers of the projection it has
        camera.left, camera.bottom = draw(st.floats(-10.0, -0.01)), draw(st.floats(-10.0, -0.01))
        camera.right, camera.top = draw(st.floats(0.01, 10.0)), draw(st.floats(0.01, 10.0))
    if camera.projection == "ortho":
        camera.near = draw(st.floats(-10.0, 5.0))
    if camera.projection == "matrix":  # a file keeps only the 16 numbers: the others are the defaults
        default = Camera()
        for key in ("fov_y_deg", "near", "far", "left", "right", "bottom", "top"):
            setattr(camera, key, getattr(default, key))
        camera.projection_matrix = draw(st.lists(st.floats(-10.0, 10.0), min_size=16, max_size=16))
    camera.viewport = draw(st.one_of(st.none(), st.lists(st.integers(1, 4096), min_size=2, max_size=2)))
    assume(scene_problem(scene) is None)
    return scene
