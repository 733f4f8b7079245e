"""The pip backend (python/psoplan_build.py) takes each fact from its one source, builds where it
is told or in its own folder outside the source tree, and says plainly what it cannot do. (The
whole pip build, wheel and install: tests/package/check_pip.sh.)"""
import email.parser
import importlib.util
import os
import subprocess
import sys

import pytest

import psoplan

PYTHON_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
_spec = importlib.util.spec_from_file_location("psoplan_build", os.path.join(PYTHON_DIR, "psoplan_build.py"))
backend = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(backend)
ROOT = os.path.dirname(PYTHON_DIR)


def test_there_is_no_sdist_and_the_error_says_how_to_build_a_wheel(tmp_path):
    with pytest.raises(backend.UnsupportedOperation) as error:
        backend.build_sdist(str(tmp_path))
    message = str(error.value)
    assert "no sdist" in message and "from a checkout only" in message and "pip install ./python" in message, message
    assert os.listdir(tmp_path) == []


def test_the_metadata_is_pyprojects_with_the_version_of_the_compiled_module(tmp_path):
    import tomllib
    with open(os.path.join(PYTHON_DIR, "pyproject.toml"), "rb") as f:
        project = tomllib.load(f)["project"]
    dist_info = backend.prepare_metadata_for_build_wheel(str(tmp_path))
    with open(tmp_path / dist_info / "METADATA", encoding="utf-8") as f:
        meta = email.parser.Parser().parse(f)
    # psoplan.__version__ is version.h's PSOPLAN_VERSION, which CMake writes from its project()
    assert meta["Version"] == psoplan.__version__ and dist_info == f"psoplan-{psoplan.__version__}.dist-info"
    assert meta["Name"] == project["name"] and meta["Summary"] == project["description"]
    assert meta.get_all("Provides-Extra") == list(project["optional-dependencies"]) != []
    assert (tmp_path / dist_info / "WHEEL").read_text().count("Tag: cp") == 1


def test_an_extras_requirement_keeps_its_own_marker():
    assert backend._with_extra("shapely", "geo") == 'shapely; extra == "geo"'
    assert backend._with_extra("tomli ; python_version < '3.11'", "old") == \
        "tomli; (python_version < '3.11') and extra == \"old\""


def _pyproject(tmp_path, project_lines):
    path = tmp_path / "pyproject.toml"
    path.write_text("[project]\n" + "\n".join(project_lines) + "\n")
    return str(path)


NAMED = ['name = "psoplan"', 'description = "d"']


@pytest.mark.parametrize("lines, fault", [
    (NAMED + ['version = "9.8.7"', 'dynamic = ["version"]'], "the version is written once, in the top CMakeLists.txt"),
    (NAMED, 'dynamic: expected ["version"]'),
    (NAMED + ['dynamic = ["version"]', 'scripts = { psoplan = "x:y" }'], "[project] scripts: not written into the wheel"),
    (['name = "psoplan"', 'dynamic = ["version"]'], "[project] description: expected a string"),
])
def test_a_pyproject_field_the_wheel_would_not_say_is_an_error(tmp_path, lines, fault):
    with pytest.raises(backend.BuildError) as error:
        backend.project_metadata(_pyproject(tmp_path, lines))
    assert fault in str(error.value), str(error.value)


def test_without_tomllib_the_error_says_which_python_is_needed(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "tomllib", None)  # `import tomllib` raises ModuleNotFoundError
    monkeypatch.setitem(sys.modules, "tomli", None)
    with pytest.raises(backend.BuildError) as error:
        backend.project_metadata(_pyproject(tmp_path, NAMED + ['dynamic = ["version"]']))
    assert "needs tomllib, new in Python 3.11" in str(error.value) and sys.executable in str(error.value)


@pytest.mark.parametrize("text, found", [
    ("cmake_minimum_required(VERSION 3.18)\nproject(psoplan VERSION 1.22.3 LANGUAGES CXX)\n", "1.22.3"),
    ("PROJECT( psoplan\n  LANGUAGES CXX\n  VERSION 4.5)\n", "4.5"),
    ("project(psoplan LANGUAGES CXX)\n", None),
    ("project(psoplan VERSION 1.0)\nproject(psoplan VERSION 2.0)\n", None),
    ("# project(psoplan VERSION 1.0)\n", None),
])
def test_the_version_is_read_from_the_project_line(tmp_path, text, found):
    (tmp_path / "CMakeLists.txt").write_text(text)
    if found is None:
        with pytest.raises(backend.BuildError, match="expected one `project"):
            backend.cmake_version(str(tmp_path / "CMakeLists.txt"))
    else:
        assert backend.cmake_version(str(tmp_path / "CMakeLists.txt")) == found


def test_the_repositorys_version_is_the_compiled_modules():
    assert backend.cmake_version() == psoplan.__version__


def test_the_version_is_written_in_one_file():
    """Only the top CMakeLists.txt's project() line holds the version (prose, *.md, may quote it):
    version.h, the wheel and psoplan.__version__ derive it."""
    found = subprocess.run(["git", "-C", ROOT, "grep", "--untracked", "-lwF", psoplan.__version__],
                           capture_output=True, text=True)
    if found.returncode not in (0, 1) or not os.path.exists(os.path.join(ROOT, ".git")):
        pytest.skip(f"not a git checkout ({found.stderr.strip()})")
    assert [f for f in found.stdout.split() if not f.endswith(".md")] == ["CMakeLists.txt"], found.stdout


def test_the_build_folder_is_the_named_one_or_its_own_outside_the_source_tree(tmp_path):
    assert backend.build_folder({"PSOPLAN_BUILD_DIR": "build"}) == os.path.join(ROOT, "build")  # from the root
    assert backend.build_folder({"PSOPLAN_BUILD_DIR": str(tmp_path)}) == str(tmp_path)
    for environ in ({}, {"PSOPLAN_BUILD_DIR": ""}, {"XDG_CACHE_HOME": str(tmp_path)}):
        own = backend.build_folder(environ)
        assert os.path.isabs(own) and not (own + os.sep).startswith(ROOT + os.sep), (environ, own)
    assert backend.build_folder({"XDG_CACHE_HOME": str(tmp_path)}).startswith(str(tmp_path / "psoplan" / "build-"))


def test_without_home_or_a_cache_folder_the_build_folder_is_asked_for(monkeypatch):
    monkeypatch.setattr(os.path, "expanduser", lambda path: path)  # what it returns without HOME
    with pytest.raises(backend.BuildError, match="set PSOPLAN_BUILD_DIR"):
        backend.build_folder({})


def _cache(**entries):
    return {"CMAKE_HOME_DIRECTORY": ROOT, "PSOPLAN_BUILD_PYTHON": "ON", "_Python3_EXECUTABLE": sys.executable,
            **entries}


def test_a_build_set_up_for_this_python_is_reused_as_it_is():
    assert backend.needs_configure("b", None, sys.executable)  # not configured yet
    assert not backend.needs_configure("b", _cache(), sys.executable)
    assert backend.needs_configure("b", _cache(PSOPLAN_BUILD_PYTHON="OFF"), sys.executable)
    assert backend.needs_configure("b", _cache(_Python3_EXECUTABLE="/nonexistent/python3"), sys.executable)


def test_a_build_of_another_checkout_is_refused(tmp_path):
    with pytest.raises(backend.BuildError, match=f"is a build of {tmp_path}, not of {ROOT}"):
        backend.needs_configure("b", _cache(CMAKE_HOME_DIRECTORY=str(tmp_path)), sys.executable)


def test_the_cmake_cache_is_read_with_its_types(tmp_path):
    (tmp_path / "CMakeCache.txt").write_text("// a comment\n# another\nCMAKE_PROJECT_VERSION:STATIC=9.8.7\n"
                                             "Python3_EXECUTABLE:UNINITIALIZED=/usr/bin/python3\nNO_TYPE=x=y\n")
    assert backend.read_cmake_cache(str(tmp_path)) == {
        "CMAKE_PROJECT_VERSION": "9.8.7", "Python3_EXECUTABLE": "/usr/bin/python3", "NO_TYPE": "x=y"}
    assert backend.read_cmake_cache(str(tmp_path / "none")) is None
