"""The challenge sets and rounds (app/core/challenges.py, app/core/practice.py): the same set, level and seed give
the same challenges; every drawn challenge meets its level's constraints; answers of the wrong type are wrong;
a round gives the hint, then the answer, and stars; the results files round-trip."""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import numpy as np
import pytest

from app.core import challenges, practice, preset_folders, presets
from app.core.model import TERM_NAMES

REPO = Path(__file__).resolve().parent.parent
SETS = challenges.shipped_sets()
SEEDS = (1, 7, 42, 2026)


def test_the_shipped_sets_follow_their_schema_and_are_not_presets() -> None:
    schema = json.loads(challenges.schema_path().read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator.check_schema(schema)
    for path in challenges.set_files():
        jsonschema.validate(json.loads(path.read_text(encoding="utf-8")), schema)
    assert [s.id for s in SETS] == ["which-term", "match", "predict", "gl-or-not"]
    assert {s.kind for s in SETS} == set(challenges.KINDS)
    assert all(len(s.levels) >= 3 for s in SETS)
    assert not any("challenges" in p.parts for p in presets.preset_files(REPO / "presets"))
    scanned = preset_folders.scan(REPO / "presets")
    assert not any("challenges" in group for group in scanned.groups), "the Presets view lists no challenge set"


@pytest.mark.parametrize("challenge_set", SETS, ids=[s.id for s in SETS])
def test_a_seed_gives_the_same_round_and_another_seed_another(challenge_set) -> None:
    for level in range(1, len(challenge_set.levels) + 1):
        first = challenges.draw_round(challenge_set, level, 42)
        again = challenges.draw_round(challenge_set, level, 42)
        assert [(c.id, c.answer) for c in first] == [(c.id, c.answer) for c in again]
        assert len(first) == challenge_set.levels[level - 1].count
        other = challenges.draw_round(challenge_set, level, 43)
        assert [c.answer for c in other] != [c.answer for c in first] or challenge_set.kind == "which_equation"


@pytest.mark.parametrize("seed", SEEDS)
def test_which_term_shows_a_picture_that_only_its_term_explains(seed) -> None:
    which = challenges.find_set("which-term")
    for level in range(1, 4):
        for challenge in challenges.draw_round(which, level, seed):
            where = challenges.sample(challenge.scene)
            assert challenge.shown is not None
            shown = challenges.vertex_colours(challenge.shown, where)
            assert challenges.differs(shown, challenges.vertex_colours(challenge.scene, where)), challenge.id
            assert challenge.answer in TERM_NAMES and challenge.choices == list(TERM_NAMES)


@pytest.mark.parametrize("seed", SEEDS)
def test_match_starts_away_from_the_target_and_predict_asks_a_number_the_probe_gives(seed) -> None:
    from app.core import analysis

    for challenge in challenges.draw_round(challenges.find_set("match"), 1, seed):
        where = challenges.sample(challenge.scene)
        assert challenge.start is not None
        assert challenges.score_delta_e(challenges.vertex_colours(challenge.scene, where),
                                        challenges.vertex_colours(challenge.start, where)) >= 2 * challenge.pass_delta_e
    for level in range(1, 4):
        for challenge in challenges.draw_round(challenges.find_set("predict"), level, seed):
            assert challenge.point is not None
            readout = analysis.readout(challenge.scene, *challenge.point)
            light = readout.lights[0]
            value = {"n_dot_vp": light.n_odot_vp, "att": light.att, "spot": light.spot,
                     "c_red": float(readout.color[0])}.get(challenge.quantity)
            if value is not None:
                assert challenge.answer == pytest.approx(value, abs=1e-4)
            assert challenges.inputs_lines(challenge) and challenges.worked_lines(challenge)


def test_an_answer_of_the_wrong_type_or_out_of_range_is_wrong_not_an_error() -> None:
    term = challenges.draw_round(challenges.find_set("which-term"), 1, 1)[0]
    number = challenges.draw_round(challenges.find_set("predict"), 1, 1)[0]
    match = challenges.draw_round(challenges.find_set("match"), 1, 1)[0]
    for challenge, answer in ((term, 3), (term, None), (term, "shininess"), (number, "0.5"), (number, True),
                              (number, float("nan")), (number, [0.5]), (match, 12.0), (match, {"x": 1.0}),
                              (match, {path: 1e6 for path in match.answer}),  # type: ignore[union-attr]
                              (match, {path: "12" for path in match.answer})):  # type: ignore[union-attr]
        assert not challenges.check(challenge, answer).correct, (challenge.kind, answer)
    assert challenges.check(term, term.answer).correct
    assert challenges.check(number, float(number.answer) + 0.9 * number.tolerance).correct  # type: ignore[arg-type]
    assert not challenges.check(number, float(number.answer) + 1.5 * number.tolerance).correct  # type: ignore[arg-type]


def test_a_round_gives_the_hint_then_the_answer_and_stars(tmp_path) -> None:
    lines: list[str] = []
    run = practice.Practice.start(challenges.find_set("which-term"), 1, 5, lines.append)
    first = run.current
    assert first is not None
    wrong = next(t for t in TERM_NAMES if t != first.answer)
    run.submit(wrong)
    assert run.feedback == "hint" and run.message and challenges.term_name(str(first.answer)) not in run.message
    run.submit(wrong)
    assert run.feedback == "answer" and challenges.term_name(str(first.answer)) in run.message
    run.next()
    second = run.current
    assert second is not None
    run.submit(next(t for t in TERM_NAMES if t != second.answer))
    run.submit(second.answer)
    assert run.feedback == "correct" and run.earned == [0, challenges.POINTS_SECOND_TRY]
    while not run.done:
        run.next()
        assert run.current is not None
        run.submit(run.current.answer)
    assert run.score == run.max_score - challenges.POINTS_FIRST_TRY - challenges.POINTS_SECOND_TRY
    assert run.stars == challenges.stars(run.score, run.max_score) < challenges.MAX_STARS
    rows = challenges.read_results("".join(lines))
    assert [row["tries"] for row in rows[:2]] == [2, 2] and [row["score"] for row in rows[:2]] == [0, 1]
    path = tmp_path / "results.jsonl"
    for line in lines:
        practice.append_result(path, line)
    assert challenges.read_results(path.read_text() + '{"time": "cut sh') == rows  # a cut last line is skipped
    table = challenges.read_results_csv(challenges.results_csv(rows), "ana")
    assert [row["student"] for row in table] == ["ana"] * len(rows)
    assert [int(str(row["score"])) for row in table] == [row["score"] for row in rows]
    with pytest.raises(challenges.ChallengeError, match="results"):
        challenges.read_results_csv("name,mark\nx,1\n", "ben")
    full = practice.Practice.start(challenges.find_set("which-term"), 1, 5)
    for _number in range(len(full.challenges)):
        assert full.current is not None
        full.submit(full.current.answer)
        full.next()
    assert full.stars == challenges.MAX_STARS
    assert practice.best_stars(rows, run.challenge_set) == {1: run.stars}


def test_a_broken_set_file_gets_one_line_that_names_what_to_fix(tmp_path) -> None:
    good = json.loads((REPO / "presets" / "challenges" / "2-match.json").read_text(encoding="utf-8"))
    cases = {"not json": "{", "format": {**good, "format": "x"}, "kind": {**good, "kind": "guess"},
             "base": {**good, "base": "missing.json"},
             "levels": {**good, "levels": [{"title": "t", "question": "q", "count": 0}]},
             "free": {**good, "levels": [{**good["levels"][0], "free": [{"path": "material.front.shine",
                                                                          "low": 1, "high": 2}]}]}}
    for name, data in cases.items():
        path = tmp_path / f"{name.replace(' ', '-')}.json"
        path.write_text(data if isinstance(data, str) else json.dumps(data), encoding="utf-8")
        with pytest.raises(challenges.ChallengeError) as error:
            challenges.load_set(path)
        message = str(error.value)
        assert "\n" not in message and str(path) in message, (name, message)


def test_match_is_scored_on_the_objects_pixels_with_ciede2000(renderer) -> None:
    from app.gpu import challenge_pictures
    from app.gpu.figures import Figures

    challenge = challenges.draw_round(challenges.find_set("match"), 1, 3)[0]
    assert isinstance(challenge.answer, dict)
    with Figures(renderer) as figures:
        pictures = challenge_pictures.drawer(figures)
        right = challenges.check(challenge, challenge.answer, pictures)
        path, value = next(iter(challenge.answer.items()))
        entry = challenge.free[0]
        near = challenges.check(challenge, {path: value * 1.02}, pictures)
        far = challenges.check(challenge, {path: entry["low"] if value > entry["low"] * 3 else entry["high"]},
                               pictures)
    assert right.correct and right.delta_e == 0.0
    assert near.delta_e is not None and far.delta_e is not None and near.delta_e < far.delta_e
    assert not far.correct and far.delta_e > challenge.pass_delta_e
    hint = challenges.hint(challenge, {path: entry["low"]})
    assert "s_rm" in hint and "broad" in hint  # the lowest s_rm: the broadest highlight


def test_the_colour_difference_is_colour_sciences_ciede2000() -> None:
    # Sharma, Wu and Dalal's CIEDE2000 test data, pair 1: Lab (50, 2.6772, -79.7751) and (50, 0, -82.7485): 2.0425
    colour = challenges._colour()
    lab = np.array([[50.0, 2.6772, -79.7751]]), np.array([[50.0, 0.0, -82.7485]])
    assert float(colour.delta_E(*lab, method="CIE 2000")[0]) == pytest.approx(2.0425, abs=1e-4)
    grey = np.full((4, 3), 0.5)
    assert challenges.score_delta_e(grey, grey) == 0.0
    assert challenges.score_delta_e(grey, grey + 0.1) > 5.0


@pytest.mark.parametrize("seed", SEEDS)
def test_the_textbooks_reflection_vector_makes_a_smaller_highlight_as_the_hint_says(seed) -> None:
    """gl-or-not's hint: at the same s_rm, the textbook's R·VP_e gives a smaller highlight than GL's n·ĥ_i."""
    for challenge in challenges.draw_round(challenges.find_set("gl-or-not"), 2, seed):
        spreads = {}
        for picture in ("gl", "textbook"):
            scene = challenges.picture_scene(challenge.scene, picture).copy()
            for term in challenges.ADDITIVE:
                setattr(scene.terms, term, term == "specular")
            where = challenges.sample(scene)
            spreads[picture] = challenges._spread(challenges.vertex_colours(scene, where,
                                                                            challenges.picture_equation(picture)))
        assert 0.0 < spreads["textbook"] < spreads["gl"], spreads
    assert "smaller highlight" in challenges.hint(challenge, None)


def test_colour_science_leaves_numpys_print_options_as_they_were() -> None:
    """colour-science sets NumPy's legacy print options at import; the exports' numbers must not change."""
    import subprocess
    import sys

    code = ("import numpy as np; before = str(np.float32(123456.79)); from app.core import challenges; "
            "challenges._colour(); print(before == str(np.float32(123456.79)) == '123456.79')")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=REPO, timeout=120)
    assert result.stdout.strip() == "True", result.stdout + result.stderr
