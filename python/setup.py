"""Builds the package with what it needs to find Undertow: the C headers it
reads its declarations from, copied in, and `_location.py` naming the
libundertow.so of the build tree it was installed from (UNDERTOW_BUILD_DIR,
else ../build beside this folder). Without a build tree the package looks
for the library at import (UNDERTOW_LIBRARY, then the system's search path:
an install by `cmake --install`)."""

import os
import shutil

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


class BuildWithLocation(build_py):
    def run(self):
        super().run()
        target = os.path.join(self.build_lib, "undertow")
        include = os.path.join(target, "include", "undertow")
        os.makedirs(include, exist_ok=True)
        for header in ("env.h", "loader.h", "frames.h", "radiation.h"):
            shutil.copy(os.path.join(ROOT, "include", "undertow", header), include)
        build = os.environ.get("UNDERTOW_BUILD_DIR") or os.path.join(ROOT, "build")
        library = os.path.join(os.path.abspath(build), "lib", "libundertow.so")
        with open(os.path.join(target, "_location.py"), "w") as f:
            f.write("# Written by setup.py: where the library this package was installed for is.\n")
            f.write(f"LIBRARY = {library if os.path.exists(library) else None!r}\n")
            f.write("INCLUDE_DIR = None  # the headers copied into the package\n")


setup(cmdclass={"build_py": BuildWithLocation})
