"""Builds the extension thmc._core from python/src/bindings against the headers in include/.

Metadata lives in pyproject.toml; the version is read from include/thmc/config.hpp, where it is
written once. Environment knobs: THMC_WERROR=1 turns compiler warnings into
errors (python/setup_venv.sh sets it); THMC_BUILD_JOBS=N compiles the binding files in N parallel
jobs (default 1).
"""
import glob
import os
import re

from pybind11.setup_helpers import ParallelCompile, Pybind11Extension
from setuptools import setup
from setuptools.command.sdist import sdist

ParallelCompile("THMC_BUILD_JOBS", default=1).install()

flags = ["-O3", "-Wall", "-Wextra", "-Wpedantic"]
if os.environ.get("THMC_WERROR", "") not in ("", "0"):
    flags.append("-Werror")

def version():
    """THMC_VERSION_MAJOR.MINOR.PATCH of include/thmc/config.hpp."""
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "include", "thmc", "config.hpp")) as f:
        text = f.read()
    parts = [re.search(rf"^#define THMC_VERSION_{p} ([0-9]+)$", text, re.M) for p in ("MAJOR", "MINOR", "PATCH")]
    if not all(parts):
        raise RuntimeError("thmc: THMC_VERSION_MAJOR / MINOR / PATCH not found in include/thmc/config.hpp")
    return ".".join(m.group(1) for m in parts)


HEADERS = sorted(glob.glob("include/thmc/**/*.hpp", recursive=True) + glob.glob("python/src/bindings/*.hpp"))


class SourceDistribution(sdist):
    """Ships the C++ headers the extension is built from (they are not Python sources)."""

    def make_release_tree(self, base_dir, files):
        super().make_release_tree(base_dir, sorted(set(files) | set(HEADERS)))


extension = Pybind11Extension(
    "thmc._core",
    sorted(glob.glob("python/src/bindings/*.cpp")),
    include_dirs=["include"],
    # Any header change rebuilds the extension (setuptools compares these against the built module).
    depends=HEADERS,
    extra_compile_args=flags,
    cxx_std=17,
)

setup(version=version(), ext_modules=[extension], cmdclass={"sdist": SourceDistribution},
      options={"build": {"build_base": "python/build"}})
