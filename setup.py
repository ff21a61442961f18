"""Builds the extension thmc._core from python/src/bindings against the headers in include/.

Metadata lives in pyproject.toml. Environment knobs: THMC_WERROR=1 turns compiler warnings into
errors (python/setup_venv.sh sets it); THMC_BUILD_JOBS=N compiles the binding files in N parallel
jobs (default 1).
"""
import glob
import os

from pybind11.setup_helpers import ParallelCompile, Pybind11Extension
from setuptools import setup
from setuptools.command.sdist import sdist

ParallelCompile("THMC_BUILD_JOBS", default=1).install()

flags = ["-O3", "-Wall", "-Wextra", "-Wpedantic"]
if os.environ.get("THMC_WERROR", "") not in ("", "0"):
    flags.append("-Werror")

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

setup(ext_modules=[extension], cmdclass={"sdist": SourceDistribution},
      options={"build": {"build_base": "python/build"}})
