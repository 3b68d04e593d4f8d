"""Languages in the pure core and the headless commands: the probe readout, the model's refusals, the preset
loader's rules and the figures' words follow the language (issue 14); every character a Korean figure draws
is in the cmap of the font it is drawn with."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from babel.messages.pofile import read_po
from fontTools.ttLib import TTFont  # type: ignore[import-untyped]
from PIL import Image

from app.core import analysis, figure_images, i18n, model, presets
from app.core.model import opengl_defaults
from tests.conftest import PRESETS, REPO

HANGUL = re.compile(r"[\uac00-\ud7a3]")
APP_PO = REPO / "app" / "locale" / "ko" / "LC_MESSAGES" / "lighting_lab.po"
# English words the readout used to print in every language: none may be left in Korean.
ENGLISH_READOUT = ("face at", "eye space", "sum before the clamp", "clamped to", "the light is", "shown at the pixel",
                   "the equation at", "switched off", "directional:", "inside the cone", "outside the cone",
                   "not a spot light", "per vertex", "vertex 1", "interpolated")


@pytest.fixture(autouse=True)
def english_after():  # type: ignore[no-untyped-def]
    yield
    i18n.set_language("en")


def lighting_lab(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "app", *args], cwd=REPO, capture_output=True, text=True,
                          timeout=120)


def _readout_lines(shading: str) -> list[str]:
    scene = opengl_defaults()
    scene.lights[1].enabled = True
    scene.lights[1].position = [0.0, 0.0, 2.0, 1.0]  # positional
    scene.lights[1].spot_cutoff = 30.0  # a spot: the cone's reason
    r = analysis.readout(scene, np.array([0.0, 0.0, -3.0]), np.array([0.0, 0.0, 1.0]))
    lines = analysis.text_lines(r, shading)  # type: ignore[arg-type]
    segments = [s.label for s in analysis.vector_segments(scene, r)]
    return lines + analysis.shown_lines(r, np.array([10, 20, 30])) + segments


def test_the_readout_is_korean_in_korean_with_its_symbols_and_numbers_kept() -> None:
    english = _readout_lines("per_fragment")
    i18n.set_language("ko")
    korean = _readout_lines("per_fragment")
    assert len(korean) == len(english)
    text = "\n".join(korean)
    assert HANGUL.search(text) and "앞면" in text and "클램프 전의 합" in text
    assert not [word for word in ENGLISH_READOUT if word in text]
    for symbol in ("VP_e", "n⊙VP_pli", "att_i", "spot_i", "f_i", "GL_LIGHT0", "e_cm", "a_cm*a_cs"):
        assert symbol in text, symbol
    numbers = re.compile(r"-?\d+\.\d{3,4}")
    assert sorted(numbers.findall("\n".join(english))) == sorted(numbers.findall(text))


def test_the_blend_lines_are_korean_in_korean() -> None:
    scene = opengl_defaults()
    triangle = np.array([[0.0, 0.0, -3.0], [1.0, 0.0, -3.0], [0.0, 1.0, -3.0]])
    normals = np.tile([0.0, 0.0, 1.0], (3, 1))
    i18n.set_language("ko")
    for flat in (False, True):
        blend = analysis.vertex_blend(scene, triangle, normals, np.array([0, 1, 2]), np.array([0.2, 0.2, -3.0]),
                                      "front", flat)
        text = "\n".join(analysis.blend_lines(blend) + analysis.shown_lines(
            analysis.readout(scene, np.array([0.2, 0.2, -3.0]), np.array([0.0, 0.0, 1.0])), np.zeros(3), blend))
        assert "정점 1" in text and "픽셀" in text
        assert not [word for word in ENGLISH_READOUT if word in text], text


@pytest.mark.parametrize("problem", [lambda: model.check_fov(0.0), lambda: model.check_attenuation(0, 0, 0),
                                     lambda: model.check_up([0, 0, 5], [0, 0, 0], [0, 0, 1]),
                                     lambda: model.check_far(1.0, 0.5)])
def test_a_refusal_reason_is_korean_and_one_line(problem) -> None:  # type: ignore[no-untyped-def]
    english = problem()
    i18n.set_language("ko")
    korean = problem()
    assert korean != english and HANGUL.search(korean) and "\n" not in korean


@pytest.mark.parametrize("text", ["", "[1]", '{"format": "x"}', '{"format": "lighting-lab-preset", "version": 1, '
                                  '"camera": {"fov_y_deg": 0}}', '{"format": "lighting-lab-preset", "version": 1, '
                                  '"lights": [{"positon": [1, 2, 3, 0]}]}', "{"])
def test_a_preset_error_is_korean_and_one_line_with_the_field_kept(text: str) -> None:
    with pytest.raises(presets.PresetError) as english:
        presets.loads(text, "lesson.json")
    i18n.set_language("ko")
    with pytest.raises(presets.PresetError) as korean:
        presets.loads(text, "lesson.json")
    message = str(korean.value)
    assert message != str(english.value) and HANGUL.search(message) and "\n" not in message
    assert message.startswith(f"lesson.json: {korean.value.path}" if korean.value.path else "lesson.json: ")
    assert korean.value.path == english.value.path


def test_every_character_of_the_korean_figure_words_is_in_the_font_it_is_drawn_with() -> None:
    """Each translation the figures draw (app/gpu/figures.py, figure_images.py), cut into runs as drawn:
    every character is in its run's font's cmap, and Hangul is drawn with the Korean subset."""
    with APP_PO.open("rb") as file:
        catalogue = read_po(file, locale="ko")
    drawn = [str(m.string) for m in catalogue if m.id and any(
        path in ("app/gpu/figures.py", "app/core/figure_images.py") for path, _line in m.locations)]
    assert len(drawn) >= 10
    cmaps: dict[Path, set[int]] = {}
    for text in drawn:
        for symbols in (False, True):
            runs = figure_images.font_runs(text, symbols)
            assert "".join(run for run, _path in runs) == text
            for run, path in runs:
                assert path is not None, "imgui-bundle's fonts are installed with the app"
                cmap = cmaps.setdefault(path, set(TTFont(path).getBestCmap()))
                missing = {c for c in run if c.isprintable() and ord(c) not in cmap}
                assert not missing, f"{text!r}: no glyph for {''.join(sorted(missing))} in {path.name}"
                if HANGUL.search(run):
                    assert path == figure_images.HANGUL_FONT


def test_a_korean_caption_draws_hangul_not_tofu() -> None:
    """The same caption's Hangul drawn with the Korean subset differs from DroidSans' (its .notdef boxes)."""
    caption = "학생의 규칙"
    fallback = figure_images.text_image([(caption, False)], 200, 16)
    droid = Image.new("RGB", (200, fallback.shape[0]), figure_images.BACKGROUND)
    from PIL import ImageDraw

    ImageDraw.Draw(droid).text((6, 3), caption, font=figure_images.font(16), fill=figure_images.TEXT)
    assert (fallback != np.asarray(droid)).any()
    runs = figure_images.font_runs(caption)
    assert [run for run, _path in runs] == ["학생의", " ", "규칙"]  # the space is DroidSans'
    assert runs[0][1] == runs[2][1] == figure_images.HANGUL_FONT != runs[1][1]


@pytest.mark.gl
@pytest.mark.parametrize("view", ["student-rule", "phong", "clamp", "split", "decomposition"])
def test_a_figure_rendered_in_korean_differs_from_the_english_one(tmp_path: Path, view: str) -> None:
    preset = str(PRESETS / "lessons" / "13-two-sided.json")
    pictures = []
    for language in ("en", "ko"):
        out = tmp_path / f"{language}.png"
        result = lighting_lab("render", preset, "-o", str(out), "--size", "120x90", "--view", view, "--beside",
                              "--lang", language)
        assert result.returncode == 0, result.stderr
        pictures.append(np.asarray(Image.open(out)))
    assert pictures[0].shape[1] == pictures[1].shape[1]
    assert pictures[0].shape != pictures[1].shape or (pictures[0] != pictures[1]).any()


@pytest.mark.gl
def test_probe_prints_korean_with_lang_ko_and_english_with_lang_en() -> None:
    preset = str(PRESETS / "lessons" / "13-two-sided.json")
    args = ("probe", preset, "--size", "96x72", "--pixel", "48,36", "--shading", "per_vertex")
    korean = lighting_lab(*args, "--lang", "ko")
    english = lighting_lab(*args, "--lang", "en")
    assert korean.returncode == 0 and english.returncode == 0, korean.stderr + english.stderr
    assert "픽셀에 보이는 색 = (" in korean.stdout and "정점 1" in korean.stdout
    assert not [word for word in ENGLISH_READOUT if word in korean.stdout]
    assert "shown at the pixel = (" in english.stdout and "interpolated from the three vertices' colours" in \
        english.stdout
    assert not HANGUL.search(english.stdout)


@pytest.mark.gl
def test_probe_errors_follow_lang() -> None:
    preset = str(PRESETS / "lessons" / "13-two-sided.json")
    outside = lighting_lab("probe", preset, "--size", "96x72", "--pixel", "200,10", "--lang", "ko")
    assert outside.returncode == 2 and outside.stdout == ""
    line = outside.stderr.strip()
    assert "\n" not in line and line.startswith("lighting-lab probe: ") and HANGUL.search(line) and "200,10" in line
    missing = lighting_lab("probe", str(REPO / "no-such.json"), "--pixel", "1,1", "--lang", "ko")
    assert missing.returncode == 2 and "그런 파일이 없다" in missing.stderr and len(missing.stderr.splitlines()) == 1


def _repair_note(home: Path, settings: dict[str, object]) -> str:
    """The note a start with this settings.json gives, in the language the app would start in."""
    import json

    from app.core.document import Document

    (home / "settings.json").write_text(json.dumps(settings), encoding="utf-8")
    document = Document(home)
    i18n.set_language(i18n.choose_language(None, document.saved_language(), {}))  # as the host does
    note = document.restore_session()
    assert note is not None
    return note


def test_the_session_repair_notes_are_in_the_saved_language_with_range_and_guess_kept(tmp_path: Path) -> None:
    settings = {"format": "lighting-lab-settings", "version": 1, "ui_scale": 0, "ui_scal": 2, "language": "ko"}
    note = _repair_note(tmp_path, settings)
    assert HANGUL.search(note) and "\n" not in note
    # the field, the range to use and the key meant survive the translation; no English sentence is left
    for kept in ("settings.json", "ui_scale", "0.5–4", "'ui_scale'", "settings.json.bad"):
        assert kept in note, (kept, note)
    for english in ("reset to", "unknown key", "did you mean", "dropped", "was kept as", "is not allowed"):
        assert english not in note, (english, note)
    (tmp_path / "en").mkdir()
    english = _repair_note(tmp_path / "en", {**settings, "language": "en"})
    assert "ui_scale: 0 is not allowed (use 0.5–4); reset to 1" in english
    assert "ui_scal: unknown key (did you mean 'ui_scale'?); dropped" in english


def test_a_file_that_cannot_be_read_is_said_so_in_korean(tmp_path: Path) -> None:
    from app.core.document import Document

    (tmp_path / "settings.json").write_text('{"language": "ko", ', encoding="utf-8")  # cut short: not JSON
    (tmp_path / "session.json").write_text("[1, 2]", encoding="utf-8")
    i18n.set_language("ko")
    note = Document(tmp_path).restore_session()
    assert note is not None and HANGUL.search(note)
    assert "settings.json" in note and "session.json" in note and "JSON" in note
    for english in ("could not be read", "is not valid JSON", "holds", "using the default settings",
                    "starting with GL's defaults", "moved to"):
        assert english not in note, (english, note)


def test_without_a_display_the_app_says_so_in_the_chosen_language() -> None:
    import os

    env = {key: value for key, value in os.environ.items() if key not in ("DISPLAY", "WAYLAND_DISPLAY")}
    result = subprocess.run([sys.executable, "-m", "app", "--lang", "ko"], cwd=REPO, capture_output=True,
                            text=True, timeout=120, env=env)
    assert result.returncode == 1 and result.stdout == ""
    line, = result.stderr.strip().splitlines()
    assert HANGUL.search(line) and "xvfb-run -a lighting-lab" in line and "DISPLAY" in line
