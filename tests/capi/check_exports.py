#!/usr/bin/env python3
"""The shared library exports exactly the header's SW_API functions: nothing missing, nothing else.

Usage: check_exports.py --header sandwater.h --library libsandwater.so [--nm nm]
Prints both differences and exits 1 if the sets are not equal.
"""
import argparse
import re
import subprocess
import sys


def header_functions(path):
    text = open(path, encoding="utf-8").read()
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)  # comments may mention SW_API
    text = re.sub(r"//[^\n]*", " ", text)
    text = re.sub(r"^\s*#.*$", " ", text, flags=re.M)  # the SW_API macro's own definition
    # SW_API <return type> <name>(   -- the return type may hold '*' and several words
    return set(re.findall(r"\bSW_API\b[^;(){}]*?\b([A-Za-z_]\w*)\s*\(", text))


def library_symbols(nm, path):
    out = subprocess.run([nm, "-D", "--defined-only", path], check=True, capture_output=True, text=True).stdout
    symbols, version_nodes = set(), set()
    for line in out.splitlines():
        parts = line.split()
        if len(parts) < 2:
            continue
        kind, name = parts[-2], parts[-1]
        name = name.split("@")[0]  # newer nm prints name@@VERSION
        if kind == "A":
            # An absolute symbol (SANDWATER_0) is the version script's
            # node definition, not a symbol the library exports.
            version_nodes.add(name)
            continue
        symbols.add(name)
    return symbols, version_nodes


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--header", required=True)
    ap.add_argument("--library", required=True)
    ap.add_argument("--nm", default="nm")
    args = ap.parse_args()

    declared = header_functions(args.header)
    exported, nodes = library_symbols(args.nm, args.library)
    if len(declared) < 10:
        print(f"FAILED: found only {len(declared)} SW_API functions in {args.header}; the parser is broken")
        return 1
    missing = sorted(declared - exported)
    extra = sorted(exported - declared)
    print(f"{len(declared)} SW_API functions in the header, {len(exported)} symbols exported "
          f"(version nodes ignored: {', '.join(sorted(nodes)) or 'none'})")
    for name in missing:
        print(f"FAILED: declared SW_API but not exported: {name}")
    for name in extra:
        print(f"FAILED: exported but not declared SW_API in the header: {name}")
    passed = len(declared & exported)
    failed = len(missing) + len(extra)
    print(f"{passed} passed, {failed} failed")
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
