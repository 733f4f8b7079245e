"""The PEP 517 backend of python/: builds the _psoplan module with the project's CMake and packs
it, with psoplan/__init__.py and its type stubs, into a wheel for this interpreter.

Each fact has one source: the version is the project() line of the top CMakeLists.txt (as for
version.h and psoplan.__version__), the rest of the metadata is python/pyproject.toml's
[project] table (read with Python 3.11's tomllib).

The CMake build folder is $PSOPLAN_BUILD_DIR when set (a relative one is taken from the
repository root): that build is reused as it is, so that after `tools/setup.sh run` the install
only packs the module. Without it the backend builds in its own folder outside the source tree,
$XDG_CACHE_HOME/psoplan/ (~/.cache/psoplan/), one per checkout and interpreter, kept for the
next install. CMAKE_BUILD_PARALLEL_LEVEL is honoured.

There is no sdist: psoplan ships wheels built from a checkout only (build_sdist says so).
"""
import base64
import hashlib
import os
import re
import subprocess
import sys
import sysconfig
import zipfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PYPROJECT = os.path.join(ROOT, "python", "pyproject.toml")
PACKAGE = "psoplan"  # the import package, as python/CMakeLists.txt builds it
# the [project] keys this backend writes into the wheel's METADATA; any other is an error, not
# a field silently left out of the wheel
_PROJECT_KEYS = {"name", "description", "requires-python", "dependencies", "optional-dependencies", "dynamic"}


class BuildError(Exception):
    """What stops the build, in one line that says what to do."""


class UnsupportedOperation(Exception):
    """PEP 517's name for a hook this backend does not offer: a frontend that wanted an sdist on
    the way to a wheel then builds the wheel directly."""


def get_requires_for_build_wheel(config_settings=None):
    return []


def build_sdist(sdist_directory, config_settings=None):
    raise UnsupportedOperation(
        "psoplan has no sdist: it ships wheels built from a checkout only (the wheel is built by the "
        "checkout's CMake). Build and install one from the repository root with "
        "`python3 -m pip install ./python`, or write it to dist/ with `python3 -m pip wheel --no-deps -w dist ./python`")


def cmake_version(cmake_lists=os.path.join(ROOT, "CMakeLists.txt")):
    """The VERSION of the project(psoplan ...) line: the one place the version is written."""
    with open(cmake_lists, encoding="utf-8") as f:
        text = f.read()
    found = re.findall(r"^[ \t]*project[ \t]*\([ \t]*psoplan\b[^)]*?\bVERSION[ \t]+([0-9]+(?:\.[0-9]+){0,3})\b",
                       text, re.MULTILINE | re.IGNORECASE)
    if len(found) != 1:
        raise BuildError(f"{cmake_lists}: expected one `project(psoplan VERSION X.Y.Z ...)` line, found {len(found)}")
    return found[0]


def _load_toml(path):
    try:
        import tomllib
    except ModuleNotFoundError:
        try:
            import tomli as tomllib  # the same parser, for Python < 3.11 (pyproject's build requirement)
        except ModuleNotFoundError:
            raise BuildError(f"psoplan_build: reading {path} needs tomllib, new in Python 3.11, and this is Python "
                             f"{sys.version.split()[0]} ({sys.executable}): build with Python 3.11 or later (Debian 12's "
                             "/usr/bin/python3 is 3.11), or install tomli for this one") from None
    with open(path, "rb") as f:
        return tomllib.load(f)


def project_metadata(pyproject=PYPROJECT):
    """pyproject.toml's [project] table, checked: every key is one this backend writes, and the
    version is not in it (it is CMake's: dynamic = ["version"])."""
    project = _load_toml(pyproject).get("project")
    if project is None:
        raise BuildError(f"{pyproject}: no [project] table")
    if "version" in project:
        raise BuildError(f"{pyproject}: [project] version: the version is written once, in the top CMakeLists.txt's "
                         "project(psoplan VERSION ...): remove it here (dynamic = [\"version\"])")
    if project.get("dynamic") != ["version"]:
        raise BuildError(f"{pyproject}: [project] dynamic: expected [\"version\"] (the version is CMake's), "
                         f"found {project.get('dynamic')!r}")
    unknown = sorted(set(project) - _PROJECT_KEYS)
    if unknown:
        raise BuildError(f"{pyproject}: [project] {', '.join(unknown)}: not written into the wheel by "
                         "python/psoplan_build.py (teach its metadata_text, or remove it)")
    for key in ("name", "description"):
        if not isinstance(project.get(key), str):
            raise BuildError(f"{pyproject}: [project] {key}: expected a string")
    return project


def _with_extra(requirement, extra):
    """The requirement for an extra: its own marker, if any, and `extra == "..."`."""
    name, _, marker = requirement.partition(";")
    condition = f'({marker.strip()}) and extra == "{extra}"' if marker.strip() else f'extra == "{extra}"'
    return f"{name.strip()}; {condition}"


def metadata_text(project, version):
    """The wheel's METADATA (core metadata 2.1) from the [project] table and CMake's version."""
    lines = ["Metadata-Version: 2.1", f"Name: {project['name']}", f"Version: {version}",
             f"Summary: {project['description']}"]
    if "requires-python" in project:
        lines.append(f"Requires-Python: {project['requires-python']}")
    lines += [f"Requires-Dist: {r}" for r in project.get("dependencies", [])]
    for extra, requirements in project.get("optional-dependencies", {}).items():
        lines.append(f"Provides-Extra: {extra}")
        lines += [f"Requires-Dist: {_with_extra(r, extra)}" for r in requirements]
    return "\n".join(lines) + "\n"


def _tag():
    interpreter = f"cp{sys.version_info.major}{sys.version_info.minor}"
    abi = interpreter + getattr(sys, "abiflags", "")
    platform = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return f"{interpreter}-{abi}-{platform}"


def _distribution(project, version):
    """The name-version stem of the wheel and its .dist-info folder."""
    return f"{re.sub(r'[-_.]+', '_', project['name']).lower()}-{version}"


def _dist_info_files(project, version):
    dist_info = f"{_distribution(project, version)}.dist-info"
    return {f"{dist_info}/METADATA": metadata_text(project, version).encode(),
            f"{dist_info}/WHEEL": (f"Wheel-Version: 1.0\nGenerator: psoplan_build\nRoot-Is-Purelib: false\n"
                                   f"Tag: {_tag()}\n").encode()}


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    project, version = project_metadata(), cmake_version()
    for name, data in _dist_info_files(project, version).items():
        os.makedirs(os.path.join(metadata_directory, os.path.dirname(name)), exist_ok=True)
        with open(os.path.join(metadata_directory, name), "wb") as f:
            f.write(data)
    return f"{_distribution(project, version)}.dist-info"


def build_folder(environ=os.environ):
    """$PSOPLAN_BUILD_DIR (relative: from the repository root, where the user typed it, not
    python/ where pip runs the backend), else this backend's own folder outside the source tree."""
    named = environ.get("PSOPLAN_BUILD_DIR")
    if named:
        return os.path.join(ROOT, named)
    cache = environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    if not os.path.isabs(cache):  # no HOME: a relative folder would be inside python/
        raise BuildError("psoplan_build: no folder to build in: set PSOPLAN_BUILD_DIR (a psoplan build to reuse, or "
                         "a new folder) or XDG_CACHE_HOME")
    checkout = hashlib.sha256(os.path.realpath(ROOT).encode()).hexdigest()[:12]
    return os.path.join(cache, "psoplan", f"build-{_tag()}-{checkout}")


def read_cmake_cache(build):
    """The entries of BUILD/CMakeCache.txt as {name: value}, or None when it is not configured."""
    try:
        with open(os.path.join(build, "CMakeCache.txt"), encoding="utf-8") as f:
            lines = f.read().splitlines()
    except FileNotFoundError:
        return None
    entries = (re.match(r"([^#/][^:=]*)(?::[A-Z]+)?=(.*)", line) for line in lines)
    return {m.group(1): m.group(2) for m in entries if m}


def needs_configure(build, cache, python):
    """Whether BUILD must be (re)configured to build the module for `python`; a build of another
    checkout is an error (packing its module would be a wheel of other sources)."""
    if cache is None:
        return True
    source = cache.get("CMAKE_HOME_DIRECTORY", "")
    if os.path.realpath(source) != os.path.realpath(ROOT):
        raise BuildError(f"psoplan_build: {build} is a build of {source or 'an unknown source'}, not of {ROOT}: set "
                         "PSOPLAN_BUILD_DIR to a build of this checkout, or unset it to build in the backend's own folder")
    configured_python = cache.get("_Python3_EXECUTABLE") or cache.get("Python3_EXECUTABLE") or ""  # found, else given
    return (cache.get("PSOPLAN_BUILD_PYTHON", "").upper() not in ("ON", "1", "TRUE", "YES")
            or os.path.realpath(configured_python) != os.path.realpath(python))


def _configure(build, python, fresh):
    if not fresh:
        print(f"psoplan_build: configuring {build} for {python} (it was not set up to build the module for it)",
              file=sys.stderr)
    command = ["cmake", "-S", ROOT, "-B", build, "-DPSOPLAN_BUILD_PYTHON=ON", f"-DPython3_EXECUTABLE={python}"]
    if fresh:
        command += ["-DCMAKE_BUILD_TYPE=Release", "-DPSOPLAN_BUILD_BENCH=OFF", "-DPSOPLAN_BUILD_TESTS=OFF"]
    subprocess.check_call(command, stdout=sys.stderr)


def _build_module(version):
    build = build_folder()
    print(f"psoplan_build: building the module in {build}", file=sys.stderr)
    # a virtualenv's interpreter is its base interpreter's ABI: build for the base, so that a
    # reused build folder keeps pointing at a Python that outlives the venv
    python = getattr(sys, "_base_executable", None) or sys.executable
    cache = read_cmake_cache(build)
    if needs_configure(build, cache, python):  # else the build is reused as it is: nothing rewritten in it
        _configure(build, python, fresh=cache is None)
    jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 2))
    subprocess.check_call(["cmake", "--build", build, "--target", "_psoplan", "-j", jobs], stdout=sys.stderr)
    built = read_cmake_cache(build).get("CMAKE_PROJECT_VERSION")
    if built != version:  # this parser and CMake's read the project() line alike
        raise BuildError(f"psoplan_build: CMake's project version is {built}, the top CMakeLists.txt read here says "
                         f"{version}: fix cmake_version() in python/psoplan_build.py")
    return os.path.join(build, "python", PACKAGE)


def _record_line(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return f"{name},sha256={digest},{len(data)}"


def _package_files(package):
    files = {}
    for entry in sorted(os.listdir(package)):
        if entry.endswith((".py", ".pyi", ".so")) or entry == "py.typed":
            with open(os.path.join(package, entry), "rb") as f:
                files[f"{PACKAGE}/{entry}"] = f.read()
    return files


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    project, version = project_metadata(), cmake_version()
    files = _package_files(_build_module(version))
    files.update(_dist_info_files(project, version))
    dist_info = f"{_distribution(project, version)}.dist-info"
    record = [_record_line(n, d) for n, d in files.items()] + [f"{dist_info}/RECORD,,"]
    files[f"{dist_info}/RECORD"] = ("\n".join(record) + "\n").encode()
    wheel = f"{_distribution(project, version)}-{_tag()}.whl"
    with zipfile.ZipFile(os.path.join(wheel_directory, wheel), "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in files.items():
            z.writestr(name, data)
    return wheel
