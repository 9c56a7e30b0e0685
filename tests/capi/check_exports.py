#!/usr/bin/env python3
"""The shared library exports exactly the C API (every SW_API function of the public headers) and the
Unity native plugin's entry points (the UNITY_INTERFACE_EXPORT functions of unity_abi.h): nothing
missing, nothing else.

Usage: check_exports.py --header sandwater.h [--header sandwater_unity.h ...] [--unity-abi unity_abi.h]
                        --library libsandwater.so [--nm nm]
Prints both differences and exits 1 if the sets are not equal.
"""
import argparse
import re
import subprocess
import sys


def declarations(path):
    text = open(path, encoding="utf-8").read()
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)  # comments may mention SW_API
    text = re.sub(r"//[^\n]*", " ", text)
    return re.sub(r"^\s*#.*$", " ", text, flags=re.M)  # the macros' own definitions


def header_functions(path):
    # SW_API <return type> <name>(   -- the return type may hold '*' and several words
    return set(re.findall(r"\bSW_API\b[^;(){}]*?\b([A-Za-z_]\w*)\s*\(", declarations(path)))


def unity_entry_points(path):
    # UNITY_INTERFACE_EXPORT <return type> UNITY_INTERFACE_API <name>(
    return set(re.findall(r"\bUNITY_INTERFACE_EXPORT\b[^;(){}]*?\bUNITY_INTERFACE_API\s+([A-Za-z_]\w*)\s*\(",
                          declarations(path)))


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
    ap.add_argument("--header", required=True, action="append", help="a public header (repeat for each)")
    ap.add_argument("--unity-abi", help="plugin/unity/unity_abi.h: its exported entry points")
    ap.add_argument("--library", required=True)
    ap.add_argument("--nm", default="nm")
    args = ap.parse_args()

    declared = set()
    for header in args.header:
        found = header_functions(header)
        if len(found) < 10:
            print(f"FAILED: found only {len(found)} SW_API functions in {header}; the parser is broken")
            return 1
        declared |= found
    unity = set()
    if args.unity_abi:
        unity = unity_entry_points(args.unity_abi)
        if len(unity) < 4:
            print(f"FAILED: found only {len(unity)} UNITY_INTERFACE_EXPORT functions in {args.unity_abi}; "
                  "the parser is broken")
            return 1
        declared |= unity
    exported, nodes = library_symbols(args.nm, args.library)
    missing = sorted(declared - exported)
    extra = sorted(exported - declared)
    print(f"{len(declared) - len(unity)} SW_API functions in {len(args.header)} header(s), {len(unity)} Unity "
          f"entry points ({', '.join(sorted(unity)) or 'none'}), {len(exported)} symbols exported "
          f"(version nodes ignored: {', '.join(sorted(nodes)) or 'none'})")
    for name in missing:
        print(f"FAILED: declared (SW_API or UNITY_INTERFACE_EXPORT) but not exported: {name}")
    for name in extra:
        print(f"FAILED: exported but declared neither SW_API in a header nor in unity_abi.h: {name}")
    passed = len(declared & exported)
    failed = len(missing) + len(extra)
    print(f"{passed} passed, {failed} failed")
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
