#!/usr/bin/env python3
"""The shared library records no NEEDED entry for EGL or GL: libEGL is loaded at run time, so the
library loads (and runs on the cpu backend) on a machine without it.

Usage: check_needed.py --library libsandwater.so (--readelf readelf | --objdump objdump)
Prints the NEEDED list and exits 1 if a forbidden library is on it.
"""
import argparse
import re
import subprocess
import sys

# libEGL.so.1, libGL.so.1, libOpenGL.so.0, libGLX.so.0, libGLESv2.so.2, libGLdispatch.so.0
FORBIDDEN = re.compile(r"^lib(EGL|GL|OpenGL|GLX|GLES\w*|GLdispatch)\.so")


def needed(args):
    if args.readelf:
        out = subprocess.run([args.readelf, "-d", args.library], check=True, capture_output=True, text=True).stdout
        # 0x0000000000000001 (NEEDED)             Shared library: [libc.so.6]
        return re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", out)
    out = subprocess.run([args.objdump, "-p", args.library], check=True, capture_output=True, text=True).stdout
    #   NEEDED               libc.so.6
    return re.findall(r"^\s*NEEDED\s+(\S+)", out, flags=re.M)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--library", required=True)
    tool = ap.add_mutually_exclusive_group(required=True)
    tool.add_argument("--readelf")
    tool.add_argument("--objdump")
    args = ap.parse_args()

    names = needed(args)
    print(f"{args.library} needs: {', '.join(names) or '(nothing)'}")
    if not any(name.startswith("libc.so") for name in names):
        print("FAILED: libc is not among the NEEDED entries; the parser or the tool is broken")
        print("0 passed, 1 failed")
        return 1
    bad = [name for name in names if FORBIDDEN.match(name)]
    for name in bad:
        print(f"FAILED: {name} is NEEDED; EGL and GL must be loaded at run time (dlopen), not linked")
    print(f"{1 if not bad else 0} passed, {len(bad)} failed")
    return 0 if not bad else 1


if __name__ == "__main__":
    sys.exit(main())
