"""`lighting-lab challenge`: the set list, a worksheet PDF with its key for every shipped set (read back with
poppler's pdftoppm and pdftotext), the key as the core makes it and the same each time, scoring answers (the key
itself, one answer changed, files of the wrong shape), Korean sheets, and bad input: one line, exit 2, no file."""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from app.core import challenges, worksheet
from app.core.i18n import set_language
from tests.test_cli import assert_one_line_error, lighting_lab

SHIPPED = ["which-term", "match", "predict", "gl-or-not"]
ALL_LEVELS = "which-term"  # the set whose every level gets a sheet
ROUNDS = [(name, 1, seed) for name in SHIPPED for seed in (1, 42)] + [(ALL_LEVELS, level, 42) for level in (2, 3)]
NO_EGL = {"EGL_PLATFORM": "no-such-platform", "__EGL_VENDOR_LIBRARY_FILENAMES": "/nonexistent/none.json"}

needs_poppler = pytest.mark.skipif(not (shutil.which("pdftoppm") and shutil.which("pdftotext")),
                                   reason="poppler-utils (pdftoppm, pdftotext) are not installed")


def round_of(name: str, level: int, seed: int) -> list[challenges.Challenge]:
    return challenges.draw_round(challenges.find_set(name), level, seed)


def words(text: str) -> str:
    """Text with its line breaks and runs of spaces as one space: pdftotext breaks lines where the PDF does."""
    return " ".join(text.split())


def pdf_text(pdf: Path, page: int | None = None) -> str:
    pages = ["-f", str(page), "-l", str(page)] if page is not None else []
    result = subprocess.run(["pdftotext", "-enc", "UTF-8", *pages, str(pdf), "-"], capture_output=True, timeout=60,
                            check=True)
    return result.stdout.decode("utf-8")


def sheet_args(name: str, level: int, seed: int, folder: Path) -> list[str]:
    return ["challenge", name, "--level", str(level), "--seed", str(seed), "--sheet", str(folder / "sheet.pdf"),
            "--key", str(folder / "key.json")]


Made = tuple[subprocess.CompletedProcess[str], Path]  # a sheet command's result, and the folder it wrote in


@pytest.fixture(scope="module")
def sheets(tmp_path_factory: pytest.TempPathFactory) -> dict[tuple[str, int, int], Made]:
    """Every round of ROUNDS written once (two at a time: the machine has two cores): result and folder."""
    def make(round_: tuple[str, int, int]) -> Made:
        folder = tmp_path_factory.mktemp("-".join(map(str, round_)))
        return lighting_lab(*sheet_args(*round_, folder)), folder

    with ThreadPoolExecutor(max_workers=2) as pool:
        return dict(zip(ROUNDS, pool.map(make, ROUNDS), strict=True))


@pytest.fixture
def english() -> Iterator[None]:
    set_language("en")
    yield
    set_language("en")


def test_list_prints_the_shipped_set_ids_in_file_order() -> None:
    result = lighting_lab("challenge", "--list")
    assert result.returncode == 0, result.stderr
    assert result.stdout.splitlines() == SHIPPED == [s.id for s in challenges.shipped_sets()]
    assert result.stderr == ""


@pytest.mark.gl
@needs_poppler
@pytest.mark.parametrize("round_", ROUNDS, ids=lambda r: "-".join(map(str, r)))
def test_the_sheet_and_its_key(sheets, round_: tuple[str, int, int], english: None, tmp_path: Path) -> None:
    name, level, seed = round_
    result, folder = sheets[round_]
    assert result.returncode == 0, result.stderr
    assert result.stdout == "" and result.stderr == ""  # no line about a character the fonts lack
    challenge_set = challenges.find_set(name)
    expected = round_of(name, level, seed)
    key_text = (folder / "key.json").read_text(encoding="utf-8")
    key = json.loads(key_text)
    assert key_text == json.dumps(challenges.key_json(challenge_set, level, seed, expected), indent=2,
                                  ensure_ascii=False) + "\n"
    assert (key["set"], key["level"], key["seed"]) == (name, level, seed)
    assert len(key["challenges"]) == challenge_set.levels[level - 1].count
    assert [c["id"] for c in key["challenges"]] == [f"{name}-{level}-{seed}-{n}" for n in range(1, len(expected) + 1)]

    pdf = folder / "sheet.pdf"
    pages = worksheet.pages_for(len(expected))
    subprocess.run(["pdftoppm", "-r", "40", "-png", str(pdf), str(tmp_path / "page")], check=True, timeout=60)
    rasters = sorted(tmp_path.glob("page-*.png"))
    assert len(rasters) == pages
    for raster in rasters:
        pixels = np.asarray(Image.open(raster).convert("RGB"))
        upper = pixels[: pixels.shape[0] * 3 // 4]  # the two challenges' pictures are in the top three quarters
        assert (upper.max(axis=2) < 100).mean() > 0.05, f"{raster.name}: no dark picture background"

    text = words(pdf_text(pdf))
    assert words(worksheet.title(challenge_set, level)) in text
    for challenge in expected:
        assert words(challenges.question_text(challenge)) in text, challenges.question_text(challenge)
    for page in range(1, pages + 1):
        head = f"Lighting Lab · {name} · level {level} · seed {seed} · page {page}/{pages}"
        assert head in pdf_text(pdf, page)


@pytest.mark.gl
def test_the_same_round_gives_the_identical_key(sheets, tmp_path: Path) -> None:
    result = lighting_lab(*sheet_args("match", 1, 42, tmp_path))
    assert result.returncode == 0, result.stderr
    _, folder = sheets["match", 1, 42]
    assert (tmp_path / "key.json").read_bytes() == (folder / "key.json").read_bytes()
    first, second = round_of("predict", 2, 7), round_of("predict", 2, 7)
    predict = challenges.find_set("predict")
    assert challenges.key_json(predict, 2, 7, first) == challenges.key_json(predict, 2, 7, second)


def check(key: Path, name: str, *more: str, level: int = 1, seed: int = 42, env: dict[str, str] | None = None
          ) -> subprocess.CompletedProcess[str]:
    return lighting_lab("challenge", name, "--level", str(level), "--seed", str(seed), "--check", str(key), *more,
                        env=env)


@pytest.mark.gl
@pytest.mark.parametrize("name", SHIPPED)
def test_the_key_itself_scores_full_marks(sheets, name: str) -> None:
    _, folder = sheets[name, 1, 42]
    result = check(folder / "key.json", name, "--json")
    assert result.returncode == 0, result.stderr
    score = json.loads(result.stdout)
    assert score["score"] == score["max_score"] == len(round_of(name, 1, 42))
    assert all(row["correct"] for row in score["challenges"])
    summary = check(folder / "key.json", name).stdout.splitlines()
    assert summary[-1] == f"score {score['max_score']}/{score['max_score']}"
    assert len(summary) == score["max_score"] + 1 and all("  correct  expected: " in line for line in summary[:-1])


def _other_term(answer: object) -> object:
    return next(term for term in ("diffuse", "specular") if term != answer)


def _other_letter(answer: object) -> object:
    return "B" if answer == "A" else "A"


def _out_of_range(answer: object) -> object:
    assert isinstance(answer, dict)
    return {path: 1000.0 for path in answer}


CHANGES = [("which-term", "a wrong term", _other_term), ("gl-or-not", "a wrong letter", _other_letter),
           ("predict", "a number far off", lambda answer: answer + 10.0),  # type: ignore[operator]
           ("match", "a value out of range", _out_of_range), ("predict", "a string for a number", lambda answer: "0.5")]


@pytest.mark.gl
@pytest.mark.parametrize(("name", "what", "change"), CHANGES, ids=[what for _, what, _ in CHANGES])
def test_one_changed_answer_scores_one_less(sheets, tmp_path: Path, name: str, what: str, change) -> None:
    _, folder = sheets[name, 1, 42]
    key = json.loads((folder / "key.json").read_text(encoding="utf-8"))
    key["challenges"][1]["answer"] = change(key["challenges"][1]["answer"])
    answers = tmp_path / "answers.json"
    answers.write_text(json.dumps(key), encoding="utf-8")
    result = check(answers, name, "--json")
    assert result.returncode == 0, result.stderr
    score = json.loads(result.stdout)
    assert score["score"] == score["max_score"] - 1
    assert [row["correct"] for row in score["challenges"]] == [index != 1 for index in range(score["max_score"])]


@pytest.mark.parametrize(("content", "needle"), [("not JSON {", "is not JSON"), ("[1, 2]", "the key's shape")],
                         ids=["not JSON", "a JSON list"])
def test_answers_not_in_the_keys_shape_get_one_line_and_exit_2(tmp_path: Path, content: str, needle: str) -> None:
    answers = tmp_path / "answers.json"
    answers.write_text(content, encoding="utf-8")
    assert_one_line_error(check(answers, "match"), 2, needle)


def test_checking_a_set_without_match_starts_no_gl(tmp_path: Path) -> None:
    """which_term is scored on names: without EGL it still checks (a match set would say so and exit 1)."""
    answers = tmp_path / "answers.json"
    expected = round_of("which-term", 1, 42)
    answers.write_text(json.dumps({"challenges": [{"id": c.id, "answer": c.answer} for c in expected]}))
    result = check(answers, "which-term", env=dict(os.environ, **NO_EGL))
    assert result.returncode == 0, result.stderr
    assert result.stdout.splitlines()[-1] == f"score {len(expected)}/{len(expected)}"


@pytest.mark.gl
@needs_poppler
def test_a_korean_sheet_builds_with_hangul_in_it(tmp_path: Path) -> None:
    result = lighting_lab(*sheet_args("which-term", 1, 1, tmp_path), "--lang", "ko")
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""
    assert (tmp_path / "key.json").is_file()
    assert re.search("[\uac00-\ud7a3]", pdf_text(tmp_path / "sheet.pdf")), "no Hangul: the term names are Korean"


@pytest.mark.parametrize("language", ["en", "ko"])
def test_every_level_of_every_set_lays_out_on_its_pages_with_every_glyph(language: str, english: None) -> None:
    """The sheet's fonts hold every character it writes, and two challenges fill a page, in both languages
    (blank pictures: only the words and the layout are looked at)."""
    set_language(language)
    for challenge_set in challenges.shipped_sets():
        for level in range(1, len(challenge_set.levels) + 1):
            round_ = challenges.draw_round(challenge_set, level, 1)
            blank = [[(picture.label, np.zeros((240, 320, 3), np.uint8)) for picture in challenges.pictures_of(c)]
                     for c in round_]
            sheet = worksheet.worksheet(challenge_set, level, 1, round_, blank)
            assert not sheet.missing, (challenge_set.id, level, sorted(sheet.missing))
            assert sheet.pages == worksheet.pages_for(len(round_)), (challenge_set.id, level)
            assert sheet.data.startswith(b"%PDF-")


BROKEN_SET = {"format": "lighting-lab-challenges", "version": 1, "id": "broken", "title": "t", "description": "d",
              "kind": "guess", "base": "../presets/lessons/03-lambert-diffuse.json", "levels": []}
BAD_INPUT = [
    (["nope", "--sheet", "{tmp}/s.pdf", "--key", "{tmp}/k.json"], "no challenge set nope"),
    (["match", "--level", "4", "--sheet", "{tmp}/s.pdf", "--key", "{tmp}/k.json"], "levels 1–3, not 4"),
    (["match", "--sheet", "{tmp}/no/s.pdf", "--key", "{tmp}/k.json"], "does not exist"),
    (["match", "--sheet", "{tmp}/s.pdf", "--key", "{tmp}/no/k.json"], "does not exist"),
    (["match", "--sheet", "{tmp}/s.png", "--key", "{tmp}/k.json"], "does not end in .pdf"),
    (["match", "--sheet", "{tmp}/s.pdf", "--key", "{tmp}/k.txt"], "does not end in .json"),
    (["match", "--sheet", "{tmp}/folder.pdf", "--key", "{tmp}/k.json"], "is a folder"),
    (["match", "--sheet", "{tmp}/s.pdf"], "--key KEY.json together"),
    (["{tmp}/broken.json", "--sheet", "{tmp}/s.pdf", "--key", "{tmp}/k.json"], "fix the challenge set file"),
    (["match", "--check", "{tmp}/k.json"], "--check needs --seed"),
]


@pytest.mark.parametrize(("args", "needle"), BAD_INPUT, ids=[needle for _, needle in BAD_INPUT])
def test_bad_input_gets_one_line_exit_2_and_no_file(tmp_path: Path, args: list[str], needle: str) -> None:
    (tmp_path / "folder.pdf").mkdir()
    (tmp_path / "broken.json").write_text(json.dumps(BROKEN_SET), encoding="utf-8")
    result = lighting_lab("challenge", *[arg.format(tmp=tmp_path) for arg in args])
    assert_one_line_error(result, 2, needle)
    assert sorted(path.name for path in tmp_path.iterdir()) == ["broken.json", "folder.pdf"]
    assert not any((tmp_path / "folder.pdf").iterdir())


def test_a_sheet_without_gl_gets_one_line_exit_1_and_no_file(tmp_path: Path) -> None:
    result = lighting_lab(*sheet_args("predict", 1, 1, tmp_path), env=dict(os.environ, **NO_EGL,
                                                                           LIBGL_DRIVERS_PATH=str(tmp_path)))
    assert_one_line_error(result, 1, "EGL")
    assert not list(tmp_path.iterdir())
