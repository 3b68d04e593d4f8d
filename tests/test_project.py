"""The project's own rules: the pure core stays pure, the code is lint- and type-clean, the README's
commands are the ones CI runs, every dependency is bounded and locked, and the shipped presets all load
and render."""

from __future__ import annotations

import ast
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name
from packaging.version import Version

from tests.conftest import PRESETS, REPO

CORE = sorted((REPO / "app" / "core").glob("*.py"))
GPU = sorted((REPO / "app" / "gpu").glob("*.py"))
GL_AND_UI = {"moderngl", "glfw", "imgui_bundle", "glcontext", "OpenGL"}
UI = {"glfw", "imgui_bundle"}


def imported_modules(path: Path) -> set[str]:
    """Every module `path` imports, as dotted names (relative imports are not used in this project)."""
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
            names.update(f"{node.module}.{alias.name}" for alias in node.names)
    return names


def roots(names: set[str]) -> set[str]:
    return {name.split(".")[0] for name in names}


def test_the_tree_shows_the_layers() -> None:
    assert len(CORE) >= 10 and len(GPU) >= 2
    assert (REPO / "app" / "ui" / "host.py").is_file() and (REPO / "app" / "ui" / "views").is_dir()


@pytest.mark.parametrize("path", CORE, ids=lambda p: p.name)
def test_the_core_imports_no_gl_no_ui_and_no_other_layer(path: Path) -> None:
    names = imported_modules(path)
    assert not roots(names) & GL_AND_UI, f"{path.name} imports GL or UI"
    assert not {n for n in names if n.startswith(("app.gpu", "app.ui"))}, f"{path.name} imports another layer"
    if path.name != "__init__.py":
        assert "must not import" in (ast.get_docstring(ast.parse(path.read_text())) or "")


@pytest.mark.parametrize("path", GPU, ids=lambda p: p.name)
def test_the_gpu_layer_imports_no_ui(path: Path) -> None:
    names = imported_modules(path)
    assert not roots(names) & UI and not {n for n in names if n.startswith("app.ui")}, f"{path.name} imports UI"


def test_the_core_loads_no_gl_or_ui_package_at_run_time() -> None:
    code = ("import sys\n" + "".join(f"import app.core.{p.stem}\n" for p in CORE if p.name != "__init__.py")
            + f"print(sorted(set(m.split('.')[0] for m in sys.modules) & {GL_AND_UI!r}))")
    result = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "[]"


def test_the_scripting_api_keeps_its_documented_names() -> None:
    from app import lighting, presets
    from app.core import lighting as core_lighting
    from app.core import presets as core_presets

    assert lighting.evaluate is core_lighting.evaluate
    for name in ("load", "loads", "save", "dumps", "PresetError"):
        assert getattr(presets, name) is getattr(core_presets, name)


def tool(name: str) -> str:
    found = shutil.which(name, path=str(Path(sys.executable).parent)) or shutil.which(name)
    if found is None:
        pytest.skip(f"{name} is not installed (pip install -e '.[test]')")
    return found


def test_ruff_is_clean() -> None:
    result = subprocess.run([tool("ruff"), "check", "app", "tests"], cwd=REPO, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr


def test_mypy_strict_is_clean_on_the_core_the_gpu_layer_and_the_ui() -> None:
    import tomllib

    config = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["mypy"]
    assert config["strict"] and {"app/core", "app/gpu", "app/ui"} <= set(config["files"])
    result = subprocess.run([tool("mypy")], cwd=REPO, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stdout + result.stderr


def readme_commands() -> list[str]:
    """The shell commands in the README's first code block."""
    text = (REPO / "README.md").read_text(encoding="utf-8")
    block = re.search(r"```(?:sh|bash|shell)?\n(.*?)```", text, re.S)
    assert block, "the README must start with a code block of commands"
    return [line for line in block.group(1).splitlines() if line.strip() and not line.lstrip().startswith("#")]


def test_readme_starts_with_the_run_and_test_commands_and_ci_runs_the_test_one() -> None:
    commands = readme_commands()
    assert len(commands) == 2, commands
    run, test = commands
    assert "lighting-lab" in run and "pip install" in run
    assert "pytest" in test and ".[test]" in test
    ci = (REPO / ".ci" / "run").read_text(encoding="utf-8")
    assert test in ci.splitlines(), "the README's test command must be the one .ci/run runs"


def test_every_shipped_preset_loads_and_renders(renderer) -> None:
    import numpy as np

    from app.core import presets
    from app.gpu.offscreen import render_image

    files = presets.preset_files(PRESETS)
    assert files, "presets/ is empty"
    for path in files:
        scene = presets.load(path)
        pixels = render_image(renderer, scene, (96, 72))
        background = np.round(np.array(scene.view.background) * 255)
        lit = np.abs(pixels.astype(float) - background).max(axis=2) > 2
        assert lit.mean() > 0.02, f"{path.name}: the object is not visible"


def test_the_readme_pictures_are_what_render_gives_today(renderer) -> None:
    """A lesson picture that no longer matches its preset (or the renderer) would mislead the reader."""
    import numpy as np
    from PIL import Image

    from app.core import presets
    from app.gpu.offscreen import render_image

    pictures = sorted((PRESETS / "pictures").glob("[0-9][0-9]-*.png")) + [PRESETS / "pictures" / "opengl-defaults.png"]
    assert len(pictures) >= 17
    for picture in pictures:
        preset = next(PRESETS.rglob(f"{picture.stem}.json"))
        shipped = np.array(Image.open(picture).convert("RGB")).astype(int)
        height, width = shipped.shape[:2]
        rendered = render_image(renderer, presets.load(preset), (width, height)).astype(int)
        assert np.abs(rendered - shipped).max() <= 2, f"{picture.name} is out of date: render {preset.name} again"


def test_the_readme_example_preset_loads_and_shows_its_spot(renderer) -> None:
    from app.core import presets
    from app.gpu.offscreen import render_image

    text = (REPO / "README.md").read_text(encoding="utf-8")
    example = re.search(r"```json\n(.*?)```", text, re.S)
    assert example, "the README shows an example preset"
    scene = presets.loads(example.group(1), "README.md")
    pixels = render_image(renderer, scene, (120, 90)).astype(int)
    assert (pixels[:, :, 0] - pixels[:, :, 2] > 60).sum() > 50, "the red spot is visible"


# ---- dependencies: ranges in pyproject.toml, exact versions in the lock CI installs ----

LOCK = REPO / "requirements" / "test.lock"
LOCKED_PLATFORM = {"python_version": "3.11", "python_full_version": "3.11.7", "sys_platform": "linux",
                   "platform_system": "Linux", "platform_machine": "x86_64", "os_name": "posix",
                   "implementation_name": "cpython", "platform_python_implementation": "CPython", "extra": "test"}


def declared_requirements() -> list[Requirement]:
    """Every runtime, test and build requirement of pyproject.toml."""
    tomllib = pytest.importorskip("tomllib", reason="tomllib is in Python ≥ 3.11")
    data = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))
    texts = data["project"]["dependencies"] + data["project"]["optional-dependencies"]["test"]
    return [Requirement(text) for text in texts + data["build-system"]["requires"]]


def locked_versions() -> dict[str, Version]:
    pins: dict[str, Version] = {}
    for line in LOCK.read_text(encoding="utf-8").splitlines():
        line = line.split("#", 1)[0].strip()
        if line:
            name, equals, version = line.partition("==")
            assert equals and ";" not in version, f"{LOCK.name}: not an exact pin: {line}"
            pins[canonicalize_name(name)] = Version(version)
    return pins


def next_breaking_release(version: Version) -> Version:
    """The next major release, or for 0.x the next minor one (0.x releases may break in a minor)."""
    return Version(f"{version.major + 1}") if version.major else Version(f"0.{version.minor + 1}")


def test_every_dependency_is_bounded_below_its_next_major_release() -> None:
    pins = locked_versions()
    for requirement in declared_requirements():
        uppers = [Version(spec.version) for spec in requirement.specifier if spec.operator == "<"]
        assert uppers, f"{requirement} has no upper bound (<): a new major release could break it"
        locked = pins[canonicalize_name(requirement.name)]
        assert min(uppers) <= next_breaking_release(locked), (
            f"{requirement} admits {next_breaking_release(locked)}, the next major release after the "
            f"locked {locked}")


def test_the_lock_pins_every_dependency_within_the_pyproject_ranges() -> None:
    pins = locked_versions()
    for requirement in declared_requirements():
        if requirement.marker and not requirement.marker.evaluate(LOCKED_PLATFORM):
            continue
        name = canonicalize_name(requirement.name)
        assert name in pins, f"{LOCK.name} has no pin for {requirement}: make it again (README)"
        assert requirement.specifier.contains(pins[name], prereleases=True), (
            f"{LOCK.name} pins {name}=={pins[name]}, outside {requirement}: make it again (README)")


def test_the_readme_gives_the_command_that_made_the_lock() -> None:
    """uv writes its command into the lock's header (without --upgrade); the README gives it in full."""
    header = LOCK.read_text(encoding="utf-8").splitlines()[:2]
    assert header[0].startswith("# This file was autogenerated by uv"), header
    made_with = header[1].removeprefix("#").strip()
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    section = readme.split("## Refreshing the lock", 1)[1].split("\n## ", 1)[0]
    refresh = next(line for line in section.splitlines() if "uv pip compile" in line)
    assert refresh.split("&& ")[-1].replace(".venv/bin/", "").replace(" --upgrade", "") == made_with
    assert f"-c requirements/{LOCK.name}" in readme_commands()[1], "the tests install the locked versions"


def test_the_readme_scripting_example_runs(tmp_path: Path) -> None:
    readme = (REPO / "README.md").read_text(encoding="utf-8")
    section = readme[readme.index("## Scripting"):]
    code = section[section.index("```python\n") + len("```python\n"):section.index("```\n", 10)]
    code = code.replace('"copy.json"', repr(str(tmp_path / "copy.json")))
    result = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stderr
    assert (tmp_path / "copy.json").is_file() and result.stdout.strip()


def ui_import_graph() -> dict[str, set[str]]:
    """app/ui's modules → the app/ui modules each imports anywhere in it (at the top, in a function, or for the
    type checker only): a name such as app.ui.views.viewport.FULL_WINDOW counts as its module."""
    files = {".".join(path.relative_to(REPO).with_suffix("").parts).removesuffix(".__init__"): path
             for path in (REPO / "app" / "ui").rglob("*.py")}
    return {module: {name for name in imported_modules(path) if name in files and name != module}
            for module, path in files.items()}


def reachable(graph: dict[str, set[str]], start: str) -> set[str]:
    seen, todo = set(), [start]
    while todo:
        for name in graph[todo.pop()] - seen:
            seen.add(name)
            todo.append(name)
    return seen


def test_only_the_host_knows_the_host_and_the_commands_and_menus_are_in_no_import_circle() -> None:
    """The commands and menus reach the window through the Shell protocol (app/ui/shell.py), not the host: no
    module of app/ui imports app.ui.host, directly or through others, and no import path from the command
    table, the menus or the shell leads back to them (once a 12-file circle through the host)."""
    graph = ui_import_graph()
    assert {"app.ui.host", "app.ui.commands", "app.ui.menus", "app.ui.shell"} <= graph.keys()
    knows_host = sorted(module for module in graph
                        if module != "app.ui.host" and "app.ui.host" in reachable(graph, module))
    assert not knows_host, f"these import the host: {knows_host}"
    for module in ("app.ui.commands", "app.ui.menus", "app.ui.shell", "app.ui.dialogs"):
        assert module not in reachable(graph, module), f"{module} imports itself through {sorted(graph[module])}"


def test_the_hooks_the_host_calls_find_the_views_that_do_that(renderer) -> None:
    """The host knows the views only through the registry and the optional hooks, found by isinstance on
    runtime-checkable Protocols: a hook renamed in a view would silently stop being called, so each hook must find
    the views that need it (the 3D view presents, draws the scene, can be busy, fills the window; the preset
    browser works when idle and uses the warm-up)."""
    pytest.importorskip("imgui_bundle")
    from app.ui.views import VIEWS, Hooks

    views = {spec.title: spec.make(renderer) for spec in VIEWS}
    try:
        hooks = Hooks.of(views.values())
        titles = {name: [title for title, view in views.items() if any(view is hooked for hooked in held)]
                  for name, held in vars(hooks).items()}
        assert titles == {"presents": ["Viewport"], "draws_scene": ["Viewport"], "busy": ["Viewport"],
                          "works_when_idle": ["Presets"], "warms_up": ["Presets"], "fills_window": ["Viewport"]}
        classes = {f"{spec.make.__module__}.{spec.make.__name__}" for spec in VIEWS}
        named = imported_modules(REPO / "app" / "ui" / "host.py") & classes
        assert not named, f"the host imports a view's class: {sorted(named)}"
    finally:
        for view in views.values():
            view.release()
