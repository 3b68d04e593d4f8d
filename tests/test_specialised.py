"""Tier 3: the specialised lighting programs (app/gpu/programs.py) draw the pixels of the uniform-driven fallback.

Random scenes (tests/strategies.py) are drawn both ways, per vertex and per fragment, after the term switch,
solo or factor view a lesson uses, and the probe's numbers match what a variant drew. Each field of a
Variant is shown to matter: a scene drawn with that one field wrong differs from the fallback, so a wrong
#define cannot pass the comparison. Renderer.warm readies every variant a toggle needs, within a time budget
if asked, and the fallback can be forced.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Iterator

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from app.core import term_switches
from app.core.lighting import evaluate
from app.core.model import SHADINGS, TERM_NAMES, Scene, Shading, opengl_defaults
from app.core.state import Lens
from app.core.term_switches import ADDITIVE_TERMS, FACTOR_TERMS, TermSwitchState
from app.gpu import programs
from app.gpu.offscreen import render_image
from app.gpu.programs import UNIFORM_SHADERS, Variant, variant_for
from app.gpu.renderer import Renderer
from tests import strategies
from tests.test_shaders import cameras, lit_scenes

pytestmark = pytest.mark.gl

SIZE = (64, 48)
# What a lesson does to the switches before a frame: (action, term), applied with app.core.term_switches.
ACTIONS = ([("none", None), ("all_on", None)] + [("toggle", name) for name in TERM_NAMES]
           + [("solo", name) for name in ADDITIVE_TERMS] + [("show", name) for name in FACTOR_TERMS])
EYES = ([1.5, 1.2, 3.0], [0.5, -3.0, 3.5], [-2.5, 0.8, -2.0])  # the front, from below (the plane's back), behind


@pytest.fixture(autouse=True)
def specialised_again(renderer: Renderer) -> Iterator[None]:
    """Every test leaves the module's renderer drawing with variants, with no shader error."""
    yield
    renderer.specialised = True
    renderer.shader_error = None


def image(renderer: Renderer, scene: Scene, lens: Lens, specialised: bool) -> np.ndarray:
    """The scene drawn as `lens` asks, by a variant or by the uniform-driven program: (H, W, 3) int."""
    renderer.specialised = specialised
    target = renderer.create_target(SIZE)
    try:
        renderer.render(scene, target.framebuffer, lens)
        return target.read_rgb().astype(int)
    finally:
        renderer.release_target(target)
        renderer.specialised = True


def difference(renderer: Renderer, scene: Scene, lens: Lens) -> int:
    """The largest difference, in 1/255 steps, between the scene drawn by its variant and by the fallback."""
    return int(np.abs(image(renderer, scene, lens, True) - image(renderer, scene, lens, False)).max())


def act(scene: Scene, lens: Lens, action: str, name: str | None) -> None:
    switches = TermSwitchState()
    if action == "toggle":
        term_switches.toggle(scene.terms, name)
    elif action == "solo":
        term_switches.solo(scene.terms, switches, name, lens)
    elif action == "show":
        term_switches.show_factor(lens, name)
    elif action == "all_on":
        term_switches.all_on(scene.terms, switches, lens)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(scene=strategies.scenes(), shading=st.sampled_from(SHADINGS), action=st.sampled_from(ACTIONS),
       eye=st.sampled_from(EYES), factor=st.sampled_from([None, *FACTOR_TERMS]))
def test_random_scenes_draw_the_same_pixels_both_ways(renderer, scene, shading, action, eye, factor) -> None:
    scene.camera.eye, scene.camera.target, scene.camera.up = eye, [0.0, 0.0, 0.0], [0.0, 1.0, 0.0]
    scene.camera.fov_y_deg, scene.camera.near, scene.camera.far = 45.0, 0.1, 100.0  # the object in view
    scene.shape.tessellation = min(scene.shape.tessellation, 16)
    lens = Lens(show_lights=False, shading=shading, factor_view=factor)
    act(scene, lens, *action)
    assert difference(renderer, scene, lens) <= 1


def rich_scene(kind: str = "sphere") -> Scene:
    """Every variant field changes this scene's pixels: four lights of each kind (a positional spot, a
    positional light, a directional spot, a 90° cone), attenuation, a local viewer, separate specular."""
    scene = lit_scenes()["spots_attenuation_local_viewer"]
    scene.light_model.color_control = "separate_specular_color"
    scene.shape.kind = kind  # type: ignore[assignment]
    scene.shape.tessellation = 24
    scene.camera.eye = [1.5, 1.0, 3.0]
    return scene


def two_sided_plane() -> Scene:
    scene = rich_scene("plane")
    scene.light_model.two_side = True
    scene.camera.eye, scene.camera.target = cameras()["below"]
    scene.material.back.diffuse = [0.1, 0.9, 0.2, 1.0]
    scene.material.back.ambient = [0.5, 0.0, 0.5, 1.0]
    return scene


def scaled_coloured_scene() -> Scene:
    """The normal rule and ColorMaterial show: a non-uniformly scaled sphere, a tracked gradient, two-sided."""
    scene = rich_scene()
    scene.transform.scale, scene.transform.rotation_deg, scene.transform.normals = [1.5, 0.6, 1.0], 25.0, "none"
    scene.color_material.enabled = True
    scene.vertex_color.pattern = "gradient"
    scene.vertex_color.color, scene.vertex_color.second_color = [1.0, 0.2, 0.0, 1.0], [0.0, 0.3, 1.0, 1.0]
    return scene


def flip_term(name: str) -> Callable[[Variant], Variant]:
    index = TERM_NAMES.index(name)
    return lambda variant: dataclasses.replace(
        variant, terms=tuple(on != (k == index) for k, on in enumerate(variant.terms)))


# A variant field, the scene where it shows, and a wrong value for it.
WRONG_FIELDS: dict[str, tuple[Callable[[], Scene], Callable[[Variant], Variant]]] = {
    "light_count": (rich_scene, lambda v: dataclasses.replace(v, light_count=v.light_count - 1)),
    "positional": (rich_scene, lambda v: dataclasses.replace(v, positional=v.positional ^ 1)),
    "spot": (rich_scene, lambda v: dataclasses.replace(v, spot=v.spot ^ 1)),
    **{f"terms.{name}": (rich_scene, flip_term(name)) for name in TERM_NAMES},
    "factor_view": (rich_scene, lambda v: dataclasses.replace(v, factor_view=programs.FACTOR_VIEWS["spot"])),
    "local_viewer": (rich_scene, lambda v: dataclasses.replace(v, local_viewer=not v.local_viewer)),
    "two_side": (two_sided_plane, lambda v: dataclasses.replace(v, two_side=not v.two_side)),
    "separate_specular_color": (rich_scene, lambda v: dataclasses.replace(
        v, separate_specular_color=not v.separate_specular_color)),
    "normal_rule": (scaled_coloured_scene, lambda v: dataclasses.replace(v, normal_rule=2)),
    "color_material_front": (scaled_coloured_scene, lambda v: dataclasses.replace(v, color_material_front=False)),
    "color_material_mode": (scaled_coloured_scene, lambda v: dataclasses.replace(v, color_material_mode=3)),
}


@pytest.mark.parametrize("field", WRONG_FIELDS)
@pytest.mark.parametrize("shading", SHADINGS)
def test_a_wrong_define_would_fail_the_comparison(renderer, monkeypatch, field, shading: Shading) -> None:
    scene_for, wrong = WRONG_FIELDS[field]
    scene, lens = scene_for(), Lens(show_lights=False, shading=shading)
    assert difference(renderer, scene, lens) <= 1, "the right variant must draw the fallback's pixels"
    monkeypatch.setattr("app.gpu.renderer.variant_for", lambda *args: wrong(variant_for(*args)))
    assert difference(renderer, scene, lens) > 1, f"a variant with {field} wrong draws the same pixels"


def test_each_light_kind_and_flag_makes_its_own_variant() -> None:
    """A spot light and the same light without its cone, a point and a direction: different programs."""
    scene = opengl_defaults()
    plain = variant_for(scene, "per_vertex")
    scene.lights[0].spot_cutoff = 30.0
    with_cone = variant_for(scene, "per_vertex")
    scene.lights[0].position = [0.0, 0.0, 2.0, 1.0]
    positional = variant_for(scene, "per_vertex")
    assert (plain.spot, with_cone.spot, positional.spot) == (0, 1, 1)
    assert (plain.positional, with_cone.positional, positional.positional) == (0, 0, 1)
    assert 'SPOT_LIGHTS true' in "\n".join(f"{k} {v}" for k, v in with_cone.defines().items())
    scene.terms.spot = False  # then the cone cannot matter: one variant for both
    assert variant_for(scene, "per_vertex").spot == 0


def toggled_scenes(scene: Scene, lens: Lens) -> Iterator[tuple[Scene, Lens]]:
    """What one key or click makes of the scene: every action of ACTIONS, each other shading, each light-model
    flag, each light switched, made directional or positional, given a cone or not."""
    for action in ACTIONS:
        copy, copy_lens = scene.copy(), dataclasses.replace(lens)
        act(copy, copy_lens, *action)
        yield copy, copy_lens
    for shading in SHADINGS:
        if shading != (lens.shading or scene.view.shading):
            yield scene, dataclasses.replace(lens, shading=shading)
    for flag in ("local_viewer", "two_side"):
        copy = scene.copy()
        setattr(copy.light_model, flag, not getattr(copy.light_model, flag))
        yield copy, lens
    copy = scene.copy()
    copy.light_model.color_control = "single_color"
    yield copy, lens
    for index in range(len(scene.lights)):
        for edit in ("enabled", "directional", "cone"):
            copy = scene.copy()
            light = copy.lights[index]
            if edit == "enabled":
                light.enabled = not light.enabled
            elif edit == "directional":
                light.position = [*light.position[:3], 0.0 if light.position[3] else 1.0]
            else:
                light.spot_cutoff = 180.0 if light.is_spot else 45.0
            yield copy, lens


def test_after_warm_no_toggle_compiles(renderer) -> None:
    scene, lens = rich_scene(), Lens(show_lights=False, shading="per_fragment")
    renderer.variants.clear()
    assert renderer.warm(scene, lens) == 0
    compiled = renderer.variants.compiled
    for toggled, toggled_lens in toggled_scenes(scene, lens):
        target = renderer.create_target((8, 8))
        renderer.render(toggled, target.framebuffer, toggled_lens)
        renderer.release_target(target)
    assert renderer.variants.compiled == compiled, "a toggle compiled a variant that warm() did not"


def test_warm_stops_when_its_time_is_up_and_goes_on_later(renderer) -> None:
    scene, lens = rich_scene(), Lens(show_lights=False)
    renderer.variants.clear()
    compiled = renderer.variants.compiled
    wanted = len(programs.variants_to_warm(scene, lens))
    left = renderer.warm(scene, lens, seconds=0.0)  # no time at all: still one variant, so that it gets on
    assert left == wanted - 1 and renderer.variants.compiled == compiled + 1
    assert renderer.warm(scene, lens, seconds=0.0) == left - 1
    assert renderer.warm(scene, lens) == 0


def test_the_uniform_driven_fallback_can_be_forced(renderer, monkeypatch) -> None:
    monkeypatch.setenv(UNIFORM_SHADERS, "1")
    with Renderer(renderer.ctx) as fallback:
        assert not fallback.specialised
        assert fallback.warm(rich_scene(), Lens()) == 0
        pixels = render_image(fallback, rich_scene(), SIZE)
        assert len(fallback.variants) == 0 and fallback.variants.compiled == 0
    monkeypatch.setenv(UNIFORM_SHADERS, "0")
    with Renderer(renderer.ctx) as specialised:
        assert specialised.specialised
        assert np.abs(render_image(specialised, rich_scene(), SIZE).astype(int) - pixels).max() <= 1
    with Renderer(renderer.ctx, specialised=False) as fallback:  # the option wins over the environment
        render_image(fallback, rich_scene(), SIZE)
        assert fallback.variants.compiled == 0


def test_a_variant_that_fails_to_compile_falls_back_and_says_so(renderer, monkeypatch) -> None:
    renderer.variants.clear()
    scene, lens = rich_scene(), Lens(show_lights=False)
    expected = image(renderer, scene, lens, False)
    monkeypatch.setattr(Variant, "defines", lambda self: {"SPECIALISED": "", "LIGHT_COUNT": "no_such_name"})
    target = renderer.create_target(SIZE)
    renderer.render(scene, target.framebuffer, lens)
    assert not renderer.specialised and "specialised" in (renderer.shader_error or "")
    assert np.abs(target.read_rgb().astype(int) - expected).max() == 0  # the fallback drew it
    renderer.release_target(target)


def test_the_variant_cache_stays_bounded(renderer, monkeypatch) -> None:
    monkeypatch.setattr(programs, "MAX_CACHED_VARIANTS", 3)
    renderer.variants.clear()
    scene, lens = rich_scene(), Lens(show_lights=False)
    for name in TERM_NAMES:
        toggled = scene.copy()
        term_switches.toggle(toggled.terms, name)
        assert difference(renderer, toggled, lens) <= 1
    assert len(renderer.variants) <= 3
    in_use = {key for buffers in renderer._meshes.values() for key in buffers.vaos if isinstance(key, Variant)}
    assert all(key in renderer.variants for key in in_use), "a released variant left a vertex array behind"


@pytest.mark.parametrize("action", ACTIONS, ids=[f"{action}-{name}" for action, name in ACTIONS])
def test_the_probe_reads_out_what_the_variant_draws(renderer, action) -> None:
    """The viewport's probe under a switched, soloed or shown term: evaluate() at the probed surface point
    gives the pixel the variant drew there (per fragment, as the probe's numbers are)."""
    scene, lens = rich_scene(), Lens(show_lights=False, shading="per_fragment")
    act(scene, lens, *action)
    size = (96, 72)
    target = renderer.create_target(size)
    renderer.render(scene, target.framebuffer, lens)
    drawn = target.read_rgb().astype(np.float64) / 255.0
    renderer.release_target(target)
    hits = 0
    for x in range(4, size[0], 11):
        for y in range(4, size[1], 9):
            hit = renderer.probe_hit(scene, size, (x, y))
            if hit is None:
                continue
            hits += 1
            lit = evaluate(scene, hit.position[None], hit.normal[None], hit.face, factor_view=lens.factor_view)
            assert np.abs(lit.color[0, :3] - drawn[y, x]).max() <= 2 / 255, (x, y)
    assert hits >= 20
