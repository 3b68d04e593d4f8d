"""The layout's word wrapping and the themes' contrast rule, without a window (the real app is checked at
every resolution, scale and theme by tests/test_app.py's layout scenario)."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st
from imgui_bundle import imgui

from app.ui import theme
from app.ui.layout import wrap_lines


def width_of(text: str) -> float:
    """A monospaced measure: 10 px a character."""
    return 10.0 * len(text)


def test_text_wraps_at_spaces_and_keeps_double_spaces() -> None:
    assert wrap_lines("d_cm  GL_DIFFUSE is the diffuse colour", 170, width_of) == [
        "d_cm  GL_DIFFUSE", "is the diffuse", "colour"]
    assert wrap_lines("one\ntwo", 1000, width_of) == ["one", "two"]


def test_a_word_wider_than_the_line_is_cut_inside_it() -> None:
    assert wrap_lines("glLightModelColorControl", 100, width_of) == ["glLightMod", "elColorCon", "trol"]


def test_a_gl_name_wider_than_the_line_breaks_after_an_underscore() -> None:
    assert wrap_lines("GL_LIGHT_MODEL_COLOR_CONTROL", 100, width_of) == ["GL_LIGHT_", "MODEL_", "COLOR_", "CONTROL"]
    # at 2× in the panel: not "GL_LIGHT_MODEL_LOCAL_VIE" / "WER"
    assert wrap_lines("GL_LIGHT_MODEL_LOCAL_VIEWER", 240, width_of) == ["GL_LIGHT_MODEL_LOCAL_", "VIEWER"]
    assert wrap_lines("on: GL_LIGHT_MODEL_LOCAL_VIEWER", 240, width_of) == ["on:", "GL_LIGHT_MODEL_LOCAL_", "VIEWER"]
    assert wrap_lines("GL_LIGHTMODEL_LOCALVIEWER", 100, width_of) == ["GL_", "LIGHTMODEL", "_LOCALVIEW", "ER"]
    # a subscript's "_" is not a GL name's: "VP_" / "pli" would part a symbol from its index as much as a cut does
    assert wrap_lines("att_i·spot_i·(n⊙VP_pli)", 100, width_of) == ["att_i·spot", "_i·(n⊙VP_p", "li)"]


def test_a_500000_character_word_is_wrapped_in_few_measures_and_whole() -> None:
    """A pasted URL or base64 string in a preset's notes: the wrapping measures slices about a line long, a
    few a line (it measured every prefix of the word, and froze the app on 10,000 characters)."""
    word = "https://example.com/" + "Ab0+/" * 100_000
    measured = 0

    def counted(text: str) -> float:
        nonlocal measured
        measured += len(text)
        if measured > 100 * len(word):  # a hang guard, far above the few line lengths a line it takes
            raise AssertionError("the wrapping measures far more than the text")
        return width_of(text)

    lines = wrap_lines(f"see {word} here", 600, counted)  # the measure count above is the check, not the clock
    assert lines[0] == "see" and lines[-1].endswith(" here")
    assert "".join(lines[1:])[:-len(" here")] == word
    assert all(width_of(line) == 600 for line in lines[1:-1])  # every cut as late as the line allows


@given(st.text(alphabet="aB ĥ⊙_\n", max_size=80), st.integers(min_value=10, max_value=300))
def test_no_line_is_wider_than_the_room_and_nothing_is_lost(text: str, room: int) -> None:
    lines = wrap_lines(text, room, width_of)
    assert all(width_of(line) <= room for line in lines)
    assert "".join(lines).replace(" ", "") == text.replace(" ", "").replace("\n", "")


def test_wcag_contrast_ratio() -> None:
    assert theme.contrast_ratio((0, 0, 0), (1, 1, 1)) == pytest.approx(21.0)
    assert theme.contrast_ratio((0.5, 0.5, 0.5), (0.5, 0.5, 0.5)) == pytest.approx(1.0)
    assert theme.contrast_ratio((0.4627, 0.4627, 0.4627), (1, 1, 1)) == pytest.approx(4.54, abs=0.01)  # #767676
    assert theme.over((1.0, 1.0, 1.0, 0.5), (0.0, 0.0, 0.0, 1.0)) == (0.5, 0.5, 0.5, 1.0)


@pytest.fixture
def imgui_context():
    context = imgui.create_context()
    yield
    imgui.destroy_context(context)


@pytest.mark.parametrize("high_contrast", [False, True], ids=["dark", "high contrast"])
def test_both_themes_meet_wcag_aa(imgui_context, high_contrast: bool) -> None:
    theme.apply_colours(high_contrast)
    assert theme.low_contrast_pairs() == []
    assert theme.palette() is (theme.HIGH_CONTRAST if high_contrast else theme.DARK)


def test_the_rule_catches_grey_on_white(imgui_context) -> None:
    theme.apply_colours(True)
    imgui.get_style().set_color_(imgui.Col_.text_disabled, imgui.ImVec4(0.6, 0.6, 0.6, 1.0))  # white_is_white's
    assert any(line.startswith("text_disabled on window_bg") for line in theme.low_contrast_pairs())


@pytest.mark.parametrize("high_contrast", [False, True], ids=["dark", "high contrast"])
def test_the_rule_checks_the_text_over_a_sliders_handle(imgui_context, high_contrast: bool) -> None:
    theme.apply_colours(high_contrast)
    style = imgui.get_style()
    text = style.color_(imgui.Col_.text)
    style.set_color_(imgui.Col_.slider_grab_active, imgui.ImVec4(text.x, text.y, text.z, 1.0))  # 1:1 while dragging
    assert any(line.startswith("text on slider_grab_active") for line in theme.low_contrast_pairs())
    frame = style.color_(imgui.Col_.frame_bg)
    style.set_color_(imgui.Col_.slider_grab, imgui.ImVec4(frame.x, frame.y, frame.z, 1.0))  # a handle not seen
    assert any(line.startswith("slider_grab on frame_bg") for line in theme.low_contrast_pairs())


def test_the_frame_clock_splits_each_frame_into_its_parts(monkeypatch) -> None:
    from app.ui import frame_clock

    now = iter([0.0, 0.010, 0.012, 0.015, 1.0, 1.020, 1.021, 1.030])
    monkeypatch.setattr(frame_clock.time, "perf_counter", lambda: next(now))
    clock = frame_clock.FrameClock()
    assert clock.text() == "frame time: no frame measured yet"
    for scene in (0.006, 0.0):  # a frame that drew the scene for 6 ms, then one that did not draw it
        clock.start()
        clock.scene = scene
        clock.built()
        clock.drawn()
        clock.swapped()
    first, second = clock.frames
    assert first == pytest.approx({"scene": 0.006, "idle_work": 0.0, "ui_build": 0.004, "ui_draw": 0.002,
                                   "swap": 0.003,
                                   "frame": 0.015})
    assert second == pytest.approx({"scene": 0.0, "idle_work": 0.0, "ui_build": 0.020, "ui_draw": 0.001,
                                    "swap": 0.009,
                                    "frame": 0.030})
    assert clock.averages()["frame"] == pytest.approx(0.0225)
    assert clock.text().startswith("frame 22.5 ms: scene 3.0 · UI 12.0")
