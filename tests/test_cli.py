"""Tier 5: the `lighting-lab` command as a subprocess, good and bad input, and the installed wheel."""

from __future__ import annotations

import json
import os
import site
import subprocess
import sys
import venv
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from app.core import presets
from app.core.camera import view_matrix
from app.core.lighting import evaluate
from app.core.model import opengl_defaults
from tests.conftest import PRESETS, REPO, hostile_preset, pasted_text


def lighting_lab(*args: str, env: dict[str, str] | None = None, cwd: Path = REPO,
                 python: str = sys.executable) -> subprocess.CompletedProcess[str]:
    return subprocess.run([python, "-m", "app", *args], cwd=cwd, capture_output=True, text=True, timeout=120,
                          env=env)


def assert_one_line_error(result: subprocess.CompletedProcess[str], status: int, *needles: str) -> None:
    assert result.returncode == status, result.stderr
    assert result.stdout == ""
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert "Traceback" not in result.stderr
    for needle in needles:
        assert needle in lines[0], lines[0]


def test_version() -> None:
    result = lighting_lab("--version")
    assert result.returncode == 0
    assert result.stdout.strip() == "lighting-lab 0.1.0"


@pytest.mark.gl
def test_render_writes_an_rgb_png_of_the_lit_colours(tmp_path) -> None:
    scene = opengl_defaults()
    scene.shape.kind = "plane"
    scene.camera.eye = [0.0, 5.0, 0.5]  # looking down onto the plane: it fills the centre of the image
    scene.lights[0].space = "world"
    scene.lights[0].position = [0.0, 1.0, 1.0, 0.0]
    preset = tmp_path / "plane.json"
    presets.save(scene, preset)
    out = tmp_path / "plane.png"
    result = lighting_lab("render", str(preset), "-o", str(out), "--size", "64x48", "--shading", "per_vertex")
    assert result.returncode == 0, result.stderr
    image = Image.open(out)
    assert image.mode == "RGB" and image.size == (64, 48)
    pixel = np.array(image)[24, 32] / 255.0
    view = view_matrix(scene.camera)
    expected = evaluate(scene, view[:3, 3][None], (view[:3, :3] @ [0.0, 1.0, 0.0])[None]).color[0, :3]
    # A directional light on a flat plane with an infinite viewer gives one colour: cos 45° · 0.8 + 0.04.
    assert expected == pytest.approx([0.04 + 0.8 * np.sqrt(0.5)] * 3)
    assert np.abs(pixel - expected).max() <= 1 / 255  # no gamma step


@pytest.mark.gl
@pytest.mark.parametrize("view", [[], ["--view", "decomposition"], ["--view", "compare", "--against", "{plain}"]],
                         ids=["picture", "decomposition", "compare"])
def test_render_draws_a_preset_with_500000_characters_of_words_as_without_them(tmp_path, view) -> None:
    """A pasted base64 string of 500,000 characters as the notes and the name: `render` writes the very
    picture or figure of the same preset without them (it draws no preset's words), in no more time than a
    hang guard allows (lighting_lab's timeout)."""
    plain = hostile_preset(tmp_path / "plain.json")
    pasted = hostile_preset(tmp_path / "pasted.json", name=pasted_text(), notes=pasted_text())
    pictures = []
    for preset in (plain, pasted):
        out = tmp_path / f"{preset.stem}.png"
        args = [arg.format(plain=plain) for arg in view]
        result = lighting_lab("render", str(preset), "-o", str(out), "--size", "64x48", *args)
        assert result.returncode == 0, result.stderr
        pictures.append(np.array(Image.open(out)))
    assert np.array_equal(*pictures)


BAD_INPUT = [
    (["render", "missing.json", "-o", "{tmp}/out.png"], "missing.json"),
    (["render", "{tmp}/broken.json", "-o", "{tmp}/out.png"], "lights[0].spot_cutoff"),
    (["render", "{tmp}/good.json", "-o", "{tmp}/out.png", "--size", "big"], "WIDTHxHEIGHT"),
    (["render", "{tmp}/good.json", "-o", "{tmp}/out.png", "--size", "0x10"], "1–16384"),
    (["render", "{tmp}/good.json", "-o", "{tmp}/out.png", "--shading", "phong"], "invalid choice"),
    (["render", "{tmp}/good.json"], "-o"),
    (["render", "{tmp}/good.json", "-o", "{tmp}/no/such/folder/out.png"], "does not exist"),
    (["render", "{tmp}/good.json", "-o", "{tmp}"], "is a folder"),
    (["--frobnicate"], "unrecognized arguments"),
    (["probe", "missing.json", "--pixel", "1,1"], "missing.json"),
    (["probe", "{tmp}/broken.json", "--pixel", "1,1"], "lights[0].spot_cutoff"),
    (["probe", "{tmp}/good.json"], "--pixel"),
    (["probe", "{tmp}/good.json", "--pixel", "1;1"], "X,Y"),
    (["probe", "{tmp}/good.json", "--pixel", "-1,5"], "pixel '-1,5': X and Y count from 0"),
    (["probe", "{tmp}/good.json", "--pixel", "3,-1"], "neither is negative"),
    (["probe", "{tmp}/good.json", "--pixel", "1,1", "--size", "-5x5"], "size '-5x5': each side must be 1–16384"),
    (["render", "{tmp}/good.json", "-o", "{tmp}/out.png", "--size", "-5x5"], "each side must be 1–16384"),
    (["render", "{tmp}/good.json", "-o", "{tmp}/x.txt"], "'x.txt' does not end in .png"),
    (["render", "{tmp}/good.json", "-o", "{tmp}/out"], "give a name such as out.png"),
    (["export", "{tmp}/good.json", "--c-snippet", "--size", "80x60"], "--size goes with --c or --glsl"),
    (["export", "{tmp}/good.json", "--c-snippet", "{tmp}/out.c", "--size", "80x60"], "leave --size out"),
    (["probe", "{tmp}/good.json", "--pixel", "80,10", "--size", "80x60"], "outside the 80x60 picture"),
    (["probe", "{tmp}/good.json", "--pixel", "1,1", "--size", "0x10"], "1–16384"),
    (["probe", "{tmp}/good.json", "--pixel", "1,1", "--shading", "phong"], "invalid choice"),
]


@pytest.mark.parametrize(("args", "needle"), BAD_INPUT, ids=[f"{args[0]}: {needle}" for args, needle in BAD_INPUT])
def test_bad_input_gets_one_line_exit_2_and_no_file(tmp_path, args, needle) -> None:
    (tmp_path / "good.json").write_text(presets.dumps(opengl_defaults()))
    broken = json.loads(presets.dumps(opengl_defaults()))
    broken["lights"][0]["spot_cutoff"] = 120
    (tmp_path / "broken.json").write_text(json.dumps(broken))
    result = lighting_lab(*[arg.format(tmp=tmp_path) for arg in args])
    assert_one_line_error(result, 2, needle)
    assert not (tmp_path / "out.png").exists()
    assert not [path.name for path in tmp_path.iterdir() if path.name not in ("good.json", "broken.json")]


def test_help_lists_the_commands_without_a_window() -> None:
    result = lighting_lab("--help")
    assert result.returncode == 0
    commands = [line.split()[0] for line in result.stdout.split("commands without a window:")[1].splitlines()
                if line.strip()]
    assert commands == ["render", "probe", "export", "import", "challenge"]
    assert lighting_lab("probe", "--help").returncode == 0
    assert lighting_lab("import", "--help").returncode == 0


PROBED = [("11-light-behind-surface", "per_fragment"), ("13-two-sided", "per_vertex"), ("13-two-sided", "flat")]
PROBE_SIZE = (96, 72)


@pytest.mark.gl
@pytest.mark.parametrize(("name", "shading"), PROBED)
def test_probe_names_the_colour_of_renders_png_at_that_pixel(tmp_path, name, shading) -> None:
    """X right and Y down from the top-left, as in the PNG: the probe reads the same pixel, and per
    fragment the equation there, per vertex the vertices' blend, flat the provoking vertex's colour, is its
    colour."""
    preset = str(PRESETS / "lessons" / f"{name}.json")
    out = tmp_path / "figure.png"
    size = "{}x{}".format(*PROBE_SIZE)
    rendered = lighting_lab("render", preset, "-o", str(out), "--size", size, "--shading", shading)
    assert rendered.returncode == 0, rendered.stderr
    png = np.array(Image.open(out)).astype(int)
    background = np.round(np.array(presets.load(preset).view.background) * 255)
    on_object = np.argwhere(np.abs(png - background).max(axis=2) > 10)  # (row, column) = (y, x)
    rows = on_object[np.linspace(0, len(on_object) - 1, 3).round().astype(int)]
    for y, x in rows.tolist():
        pixel = png[y, x]
        text = lighting_lab("probe", preset, "--size", size, "--pixel", f"{x},{y}", "--shading", shading)
        assert text.returncode == 0, text.stderr
        assert f"shown at the pixel = ({pixel[0]}, {pixel[1]}, {pixel[2]})/255" in text.stdout
        assert ("interpolated from the three vertices' colours" in text.stdout) == (shading == "per_vertex")
        assert ("the colours of its provoking vertex, vertex 3" in text.stdout) == (shading == "flat")
        found = lighting_lab("probe", preset, "--size", size, "--pixel", f"{x},{y}", "--shading", shading, "--json")
        assert found.returncode == 0, found.stderr
        report = json.loads(found.stdout)
        assert report["pixel"] == [x, y] and report["shading"] == shading
        np.testing.assert_allclose(report["shown"], pixel / 255.0)
        if shading == "per_fragment":
            colour = report["c"]
        else:
            colour = report["blend"]["c (provoking vertex)" if shading == "flat" else "c (interpolated)"]
        assert np.abs(np.array(colour[:3]) - pixel / 255.0).max() <= 2 / 255, (x, y)


@pytest.mark.gl
def test_probe_json_keys_every_number_by_its_symbol() -> None:
    preset = str(PRESETS / "lessons" / "13-two-sided.json")
    result = lighting_lab("probe", preset, "--size", "96x72", "--pixel", "48,36", "--json")
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    assert {"pixel", "shown", "V", "n", "face", "VP_e", "terms", "lights", "c_pri before the clamp",
            "c_sec before the clamp", "c_pri", "c_sec", "c", "blend"} <= report.keys()
    assert {"VP_pli", "‖VP_pli‖", "att_i", "spot_i", "ĥ_i", "n·VP_pli", "n⊙VP_pli", "n·ĥ_i", "n⊙ĥ_i", "f_i",
            "(n⊙ĥ_i)^s_rm"} <= report["lights"][0].keys()
    assert {t["symbol"] for t in report["terms"]} >= {"e_cm", "a_cm*a_cs", "att_0·spot_0·(n⊙VP_pl0) d_cm*d_cl0"}
    assert {"V_k", "n_k", "w_k", "c_pri_k", "c_sec_k", "c (interpolated)"} <= report["blend"].keys()
    assert sum(report["blend"]["w_k"]) == pytest.approx(1.0)
    per_fragment = lighting_lab("probe", preset, "--size", "96x72", "--pixel", "48,36", "--json",
                                "--shading", "per_fragment")
    assert "blend" not in json.loads(per_fragment.stdout)


@pytest.mark.gl
@pytest.mark.parametrize("as_json", [False, True])
def test_probe_off_the_object_gets_one_line_and_exit_1(tmp_path, as_json) -> None:
    (tmp_path / "good.json").write_text(presets.dumps(opengl_defaults()))
    result = lighting_lab("probe", str(tmp_path / "good.json"), "--size", "80x60", "--pixel", "0,0",
                          *(["--json"] if as_json else []))
    assert_one_line_error(result, 1, "0,0", "background")


def test_render_without_egl_says_what_to_install(tmp_path) -> None:
    (tmp_path / "good.json").write_text(presets.dumps(opengl_defaults()))
    env = dict(os.environ, EGL_PLATFORM="no-such-platform", LIBGL_DRIVERS_PATH=str(tmp_path),
               __EGL_VENDOR_LIBRARY_FILENAMES=str(tmp_path / "none.json"))
    result = lighting_lab("render", str(tmp_path / "good.json"), "-o", str(tmp_path / "out.png"), env=env)
    assert_one_line_error(result, 1, "EGL")
    assert not (tmp_path / "out.png").exists()


def test_the_app_without_a_display_says_what_to_do() -> None:
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    result = lighting_lab(env=env)
    assert_one_line_error(result, 1, "no display", "xvfb-run")


@pytest.mark.gl
@pytest.mark.slow
def test_the_built_wheel_installs_and_renders_every_shipped_preset(tmp_path) -> None:
    """A non-editable install must find shaders/ and presets/ inside the package."""
    wheel_dir = tmp_path / "wheel"
    built = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q",
                            "-w", str(wheel_dir), str(REPO)], capture_output=True, text=True, timeout=300)
    assert built.returncode == 0, built.stderr
    (wheel,) = wheel_dir.glob("lighting_lab-*.whl")
    env_dir = tmp_path / "venv"
    venv.EnvBuilder(with_pip=True).create(env_dir)
    python = str(env_dir / "bin" / "python")
    installed = subprocess.run([python, "-m", "pip", "install", "--no-deps", "-q", str(wheel)],
                               capture_output=True, text=True, timeout=300)
    assert installed.returncode == 0, installed.stderr
    # The dependencies come from this interpreter's site-packages, appended after the new venv's own,
    # so `app` itself is the installed wheel (the editable checkout's .pth files are not processed).
    new_site = subprocess.run([python, "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"],
                              capture_output=True, text=True).stdout.strip()
    Path(new_site, "dependencies.pth").write_text("\n".join(site.getsitepackages()) + "\n")
    outside = tmp_path / "elsewhere"  # not the repo: the package must not find the checkout's folders
    outside.mkdir()
    code = "import app.core.resources as r; print(r.shaders_dir()); print(r.presets_dir())"
    where = subprocess.run([python, "-c", code], cwd=outside, capture_output=True, text=True, timeout=60)
    assert where.returncode == 0, where.stderr
    assert all("site-packages" in line for line in where.stdout.splitlines()), where.stdout
    for preset in presets.preset_files(PRESETS):
        out = outside / f"{preset.stem}.png"
        result = lighting_lab("render", str(preset), "-o", str(out), "--size", "80x60", cwd=outside,
                              python=str(env_dir / "bin" / "python"))
        assert result.returncode == 0, f"{preset.name}: {result.stderr}"
        assert Image.open(out).size == (80, 60)


@pytest.mark.parametrize("kind", ["missing", "fifo", "folder"])
def test_the_app_refuses_a_preset_that_is_no_file_before_it_opens_a_window(tmp_path: Path, kind: str) -> None:
    target = tmp_path / "p.json"
    if kind == "fifo":
        os.mkfifo(target)
    elif kind == "folder":
        target.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    result = subprocess.run([sys.executable, "-m", "app", str(target)], cwd=REPO, env=env, capture_output=True,
                            text=True, timeout=60)
    assert result.returncode == 2, result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and str(target) in lines[0] and "Traceback" not in result.stderr, result.stderr


def test_lang_takes_only_a_shipped_language() -> None:
    result = lighting_lab("render", str(PRESETS / "opengl-defaults.json"), "-o", "/tmp/never.png", "--lang", "fr")
    assert_one_line_error(result, 2, "--lang", "en", "ko")
    assert not Path("/tmp/never.png").exists()


def test_export_glsl_writes_the_pair_and_refuses_a_file_as_folder(tmp_path) -> None:
    preset = str(PRESETS / "lessons" / "10-spot-per-fragment.json")
    out = tmp_path / "shaders"
    result = lighting_lab("export", preset, "--glsl", str(out))
    assert result.returncode == 0, result.stderr
    vertex, fragment = (out / "lighting.vert").read_text(), (out / "lighting.frag").read_text()
    assert vertex.startswith("#version 330 core") and fragment.startswith("#version 330 core")
    assert "(eq. 2.5)" in fragment  # lesson 10's light has a cone: spot_0 is computed
    assert not any(line.lstrip().startswith("uniform") for line in (vertex + fragment).splitlines())
    blocker = tmp_path / "a-file"
    blocker.write_text("keep me")
    result = lighting_lab("export", preset, "--glsl", str(blocker))
    assert_one_line_error(result, 2, "not a folder")
    assert blocker.read_text() == "keep me"


def test_a_reader_that_goes_away_ends_probe_quietly() -> None:
    """`lighting-lab probe … | head -1`: the pipe's reader leaves before the readout is written. The command
    ends with status 0 and no traceback (Python reports EPIPE as BrokenPipeError)."""
    read_end, write_end = os.pipe()
    os.close(read_end)  # the reader has gone before anything is written
    try:
        lesson = PRESETS / "lessons" / "11-light-behind-surface.json"
        result = subprocess.run([sys.executable, "-m", "app", "probe", str(lesson), "--pixel", "400,300"], cwd=REPO,
                                stdout=write_end, stderr=subprocess.PIPE, text=True, timeout=120)
    finally:
        os.close(write_end)
    assert result.returncode == 0 and "Traceback" not in result.stderr, result.stderr[-2000:]
