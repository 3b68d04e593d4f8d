"""The preset format's JSON Schema (presets/preset.schema.json, draft 2020-12) and the loader agree.

Every shipped preset and every saved scene validates; each malformed preset of tests/test_presets.py that
the loader refuses is refused by the schema too, except the rules listed in LOADER_ONLY, which a JSON
Schema cannot state (or which live below JSON, in the bytes of the file).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any
from urllib.parse import urljoin, urlparse
from urllib.request import url2pathname

import jsonschema
import pytest
from hypothesis import HealthCheck, given, settings

from app.core import presets
from app.core.model import Scene, opengl_defaults
from tests import strategies
from tests.conftest import PRESETS
from tests.test_presets import BAD, MISSING

SCHEMA = json.loads(presets.schema_path().read_text(encoding="utf-8"))
VALIDATOR = jsonschema.Draft202012Validator(SCHEMA)

# Malformed presets the loader refuses and the schema cannot: case id → the rule, and why no schema says it.
LOADER_ONLY = {
    # below JSON: the schema sees a parsed document, not the file's bytes
    "not-utf8": "UTF-8 only: a schema validates parsed JSON, not the file's encoding",
    "utf16": "UTF-8 only (as above)",
    "larger-than-1-mib": "1 MiB at most: a schema has no size of the file",
    "truncated-json": "valid JSON syntax: not JSON, so there is nothing to validate",
    "missing-comma": "valid JSON syntax (as above)",
    "trailing-comma": "valid JSON syntax (as above)",
    "empty-file": "valid JSON syntax (as above)",
    "deeply-nested": "nesting depth: Python's JSON parser gives up first",
    "nan": "NaN is not JSON (RFC 8259); Python's parser accepts it, the loader refuses it",
    "infinity": "Infinity is not JSON (as above)",
    "minus-infinity": "-Infinity is not JSON (as above)",
    "duplicate-key": "a key written twice: JSON parsers keep the last one, so a schema never sees the first",
    "lone-surrogate-name": "an unpaired UTF-16 surrogate: valid JSON text, but no UTF-8 can store it",
    "missing-file": "the file must exist: nothing to validate",
    # semantic rules across fields, or on how a number is written
    "point-beyond-limit": "the light's point xyz/w within ±1e6: a quotient of two fields",
    "near-equals-far": "near < far: a comparison of two fields",
    "near-beyond-far": "near < far (as above)",
    "near-beyond-default-far": "near < far, with far's default (as above)",
    "far-below-default-near": "near < far, with near's default (as above)",
    "eye-equals-target": "eye ≠ target: a comparison of two fields",
    "up-parallel": "up not parallel to target − eye: geometry of three fields",
    "up-antiparallel": "up not parallel to target − eye (as above)",
    "tessellation-64.0": "an integer written without a decimal point: JSON Schema's integer type accepts 64.0",
    "version-float": "version 1 written as 1, not 1.0: JSON Schema compares numbers by value, so const 1 takes 1.0",
}


def schema_accepts(content: Any) -> bool | None:
    """True/False: the schema's verdict on a preset's text; None where the text is not strict JSON."""
    if content is MISSING or isinstance(content, bytes):
        return None

    def refuse_constant(name: str) -> None:
        raise ValueError(name)

    try:
        document = json.loads(content, parse_constant=refuse_constant)
    except (ValueError, RecursionError):
        return None
    return VALIDATOR.is_valid(document)


def test_the_schema_is_a_valid_draft_2020_12_schema() -> None:
    jsonschema.Draft202012Validator.check_schema(SCHEMA)
    assert SCHEMA["$schema"] == "https://json-schema.org/draft/2020-12/schema"


def test_the_schema_ships_inside_the_package_with_the_presets() -> None:
    assert presets.schema_path() == PRESETS / presets.SCHEMA_NAME
    assert presets.SCHEMA_NAME not in [path.name for path in presets.preset_files(PRESETS)]


@pytest.mark.parametrize("path", presets.preset_files(PRESETS), ids=lambda p: str(p.relative_to(PRESETS)))
def test_every_shipped_preset_validates_and_names_the_schema(path: Path) -> None:
    document = json.loads(path.read_text(encoding="utf-8"))
    VALIDATOR.validate(document)
    linked = Path(url2pathname(urlparse(urljoin(path.resolve().as_uri(), document["$schema"])).path))
    assert linked == presets.schema_path().resolve(), f"{path.name}: $schema {document['$schema']} is not the schema"


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(strategies.scenes())
def test_every_legal_scene_the_app_writes_validates(scene: Scene) -> None:
    VALIDATOR.validate(json.loads(presets.dumps(scene)))


def test_a_preset_saved_elsewhere_links_the_installed_schema_by_uri(tmp_path: Path) -> None:
    path = tmp_path / "lesson.json"
    presets.save(opengl_defaults(), path)
    document = json.loads(path.read_text(encoding="utf-8"))
    assert document["$schema"] == presets.schema_path().resolve().as_uri()
    VALIDATOR.validate(document)
    assert presets.load(path) == opengl_defaults()  # the loader reads and ignores $schema


@pytest.mark.parametrize(("content", "path"), [case[1:3] for case in BAD], ids=[case[0] for case in BAD])
def test_the_schema_refuses_what_the_loader_refuses(content: Any, path: str, request: pytest.FixtureRequest) -> None:
    case = request.node.callspec.id
    verdict = schema_accepts(content)
    if case in LOADER_ONLY:
        assert verdict is not False, f"{case}: the schema does refuse it; take it out of LOADER_ONLY"
    else:
        assert verdict is False, f"{case} ({path}): the loader refuses it, the schema accepts it"


def test_loader_only_lists_only_cases_of_the_corpus() -> None:
    assert set(LOADER_ONLY) <= {case[0] for case in BAD}


def test_a_preset_saved_beside_a_copy_of_the_schema_links_the_copy(tmp_path: Path) -> None:
    (tmp_path / presets.SCHEMA_NAME).write_bytes(presets.schema_path().read_bytes())
    presets.save(opengl_defaults(), tmp_path / "lesson.json")
    assert json.loads((tmp_path / "lesson.json").read_text(encoding="utf-8"))["$schema"] == "./preset.schema.json"
    assert presets.preset_files(tmp_path) == [tmp_path / "lesson.json"]  # the schema is no preset
