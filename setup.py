"""Builds the tentou Python package: the C extension tentou._core, compiled together with the
library's own sources (lib/), so that `pip install .` needs nothing but a C compiler and
libyaml. The library's files are compiled with the flags the Makefile gives them (C99,
pedantic, no FP contraction), the binding's with the same minus -pedantic (Python.h is not
pedantic C99); everything with hidden visibility, so the module exports its init function only.
Objects are compiled in parallel and reused while newer than their sources, the headers and
this file.

Environment: TENTOU_SANITIZE=1 builds with AddressSanitizer and UndefinedBehaviorSanitizer;
TENTOU_BUILD_DIR (default build/python) is where the objects and the built module go."""
import glob
import os
import platform
import re
import subprocess
from concurrent.futures import ThreadPoolExecutor

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))
os.chdir(ROOT)
BUILD = os.environ.get("TENTOU_BUILD_DIR", os.path.join("build", "python"))
SANITIZE = os.environ.get("TENTOU_SANITIZE") == "1"


def version():
    with open("include/tentou.h") as f:
        return re.search(r'#define TN_VERSION_STRING "([^"]+)"', f.read()).group(1)


def pkg_config(flag, package, fallback):
    try:
        out = subprocess.run(["pkg-config", flag, package], check=True, capture_output=True,
                             text=True).stdout
        return out.split()
    except (OSError, subprocess.CalledProcessError):
        return fallback


COMMON = ["-std=c99", "-O3", "-g", "-Wall", "-Wextra", "-ffp-contract=off", "-fno-fast-math",
          "-fno-tree-vectorize", "-fvisibility=hidden", "-D_POSIX_C_SOURCE=200809L"]
# the lanes' files and the AVX-512 build of the one-by-one step, each for its vector
# instructions, as the Makefile compiles them
X86 = platform.machine().lower() in ("x86_64", "amd64", "i386", "i486", "i586", "i686")
LANE_FLAGS = {"lib/sim/lanes4.c": ["-mavx2"], "lib/sim/lanes8.c": ["-mavx512f"],
              "lib/engine/step_avx512.c": ["-mavx512f", "-mtune=skylake-avx512"]} if X86 else {}
LIB_FLAGS = COMMON + ["-pedantic"] + pkg_config("--cflags", "yaml-0.1", [])
SAN_FLAGS = ["-O1", "-fsanitize=address,undefined", "-fno-omit-frame-pointer",
             "-fno-sanitize-recover=all"] if SANITIZE else []
LIB_SOURCES = sorted(glob.glob("lib/*/*.c"))
BINDING_SOURCES = sorted(glob.glob("python/src/*.c"))
HEADERS = sorted(glob.glob("include/**/*.h", recursive=True) + glob.glob("lib/*/*.h") +
                 glob.glob("python/src/*.h"))


class BuildExt(build_ext):
    """Compiles the two groups of sources with their own flags, in parallel, incrementally."""

    def build_extension(self, ext):
        cc = self.compiler
        temp = os.path.join(BUILD, "obj-san" if SANITIZE else "obj")
        # an object is stale when its source, any header or these flags (this file) changed
        newest_header = max(os.path.getmtime(h) for h in HEADERS + [__file__])

        def compile_one(job):
            source, flags = job
            obj = os.path.join(temp, os.path.splitext(source)[0] + ".o")
            if (os.path.exists(obj) and os.path.getmtime(obj) >= newest_header and
                    os.path.getmtime(obj) >= os.path.getmtime(source)):
                return obj
            os.makedirs(os.path.dirname(obj), exist_ok=True)
            cc.compile([source], output_dir=temp, include_dirs=["include", "lib"],
                       extra_postargs=flags + SAN_FLAGS)
            return obj

        jobs = ([(s, LIB_FLAGS + LANE_FLAGS.get(s, [])) for s in LIB_SOURCES] +
                [(s, COMMON) for s in BINDING_SOURCES])
        with ThreadPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
            objects = list(pool.map(compile_one, jobs))
        cc.link_shared_object(
            objects, self.get_ext_fullpath(ext.name),
            libraries=["pthread", "m"],
            extra_postargs=pkg_config("--libs", "yaml-0.1 expat", ["-lyaml", "-lexpat"]) + SAN_FLAGS)


setup(
    version=version(),
    ext_modules=[Extension("tentou._core", sources=LIB_SOURCES + BINDING_SOURCES,
                           depends=HEADERS)],
    cmdclass={"build_ext": BuildExt},
    options={"build": {"build_base": BUILD}, "egg_info": {"egg_base": BUILD}},
)
