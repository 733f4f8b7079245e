"""The PEP 517 backend of python/: builds the _psoplan module with the project's CMake and packs
it, with psoplan/__init__.py and its type stubs, into a wheel for this interpreter.

The CMake build folder is $PSOPLAN_BUILD_DIR (a relative one from the repository root), else
the project's build/, so that after `tools/setup.sh run` the install only links the module;
CMAKE_BUILD_PARALLEL_LEVEL is honoured.
"""
import base64
import hashlib
import os
import subprocess
import sys
import sysconfig
import zipfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
NAME, VERSION = "psoplan", "0.2.0"


def get_requires_for_build_wheel(config_settings=None):
    return []


def _tag():
    interpreter = f"cp{sys.version_info.major}{sys.version_info.minor}"
    abi = interpreter + getattr(sys, "abiflags", "")
    platform = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return f"{interpreter}-{abi}-{platform}"


def _build_module():
    # pip runs this backend in python/: a relative folder is taken from the repository root, as
    # the user who typed it there meant (not python/build, a second whole build)
    build = os.path.join(ROOT, os.environ.get("PSOPLAN_BUILD_DIR", "build"))
    # a virtualenv's interpreter is its base interpreter's ABI: build for the base, so that the
    # project's build folder keeps pointing at a Python that outlives the venv
    python = getattr(sys, "_base_executable", None) or sys.executable
    configure = ["cmake", "-S", ROOT, "-B", build, "-DPSOPLAN_BUILD_PYTHON=ON", f"-DPython3_EXECUTABLE={python}"]
    if not os.path.exists(os.path.join(build, "CMakeCache.txt")):
        configure += ["-DCMAKE_BUILD_TYPE=Release", "-DPSOPLAN_BUILD_BENCH=OFF"]
    subprocess.check_call(configure, stdout=sys.stderr)
    jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 2))
    subprocess.check_call(["cmake", "--build", build, "--target", "_psoplan", "-j", jobs], stdout=sys.stderr)
    return os.path.join(build, "python", NAME)


def _record_line(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return f"{name},sha256={digest},{len(data)}"


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    package = _build_module()
    tag = _tag()
    dist_info = f"{NAME}-{VERSION}.dist-info"
    files = {}
    for entry in sorted(os.listdir(package)):
        if entry.endswith((".py", ".pyi", ".so")) or entry == "py.typed":
            with open(os.path.join(package, entry), "rb") as f:
                files[f"{NAME}/{entry}"] = f.read()
    files[f"{dist_info}/METADATA"] = (
        f"Metadata-Version: 2.1\nName: {NAME}\nVersion: {VERSION}\n"
        "Summary: Exact, collision-free paths for a disk robot among polygon and circle obstacles\n"
        "Requires-Python: >=3.9\nRequires-Dist: numpy\n").encode()
    files[f"{dist_info}/WHEEL"] = (
        f"Wheel-Version: 1.0\nGenerator: psoplan_build\nRoot-Is-Purelib: false\nTag: {tag}\n").encode()
    record = [_record_line(n, d) for n, d in files.items()] + [f"{dist_info}/RECORD,,"]
    files[f"{dist_info}/RECORD"] = ("\n".join(record) + "\n").encode()
    wheel = f"{NAME}-{VERSION}-{tag}.whl"
    with zipfile.ZipFile(os.path.join(wheel_directory, wheel), "w", zipfile.ZIP_DEFLATED) as z:
        for name, data in files.items():
            z.writestr(name, data)
    return wheel
