#!/usr/bin/env python3
"""Fails if the public headers (every texgraph/*.h a host gets, but texgraph/json.h and
texgraph/json_value.h, which exist to bring nlohmann::json) include a third-party header other than glm,
the one docs/embedding.md names. One compilation of a file including them all, with g++ -H; a poisoned
<nlohmann/json.hpp> that #errors sits first on the include path as well.

    public_headers_check.py CXX INCLUDE_DIR...
"""
import os
import subprocess
import sys
import tempfile

OPTIONAL = {"texgraph/json.h", "texgraph/json_value.h"}
# Folders of the compiler's system include path that hold the C and C++ standard libraries, and glm.
STANDARD = {"c++", "x86_64-linux-gnu", "aarch64-linux-gnu", "linux", "asm", "asm-generic", "sys", "bits",
            "gnu"}
DOCUMENTED = {"glm"}


def main():
    cxx, include_dirs = sys.argv[1], [os.path.abspath(d) for d in sys.argv[2:]]
    headers = sorted({os.path.relpath(os.path.join(root, f), d)
                      for d in include_dirs for root, _, files in os.walk(os.path.join(d, "texgraph"))
                      for f in files if f.endswith(".h")} - OPTIONAL)
    if "texgraph/texgraph.h" not in headers:
        sys.exit(f"public_headers_check: no texgraph/texgraph.h under {include_dirs}")
    with tempfile.TemporaryDirectory() as tmp:
        os.makedirs(os.path.join(tmp, "poison", "nlohmann"))
        with open(os.path.join(tmp, "poison", "nlohmann", "json.hpp"), "w") as f:
            f.write('#error "a public texgraph header includes <nlohmann/json.hpp>"\n')
        src = os.path.join(tmp, "all_headers.cpp")
        with open(src, "w") as f:
            f.writelines(f"#include <{h}>\n" for h in headers)
        cmd = [cxx, "-std=c++20", "-fsyntax-only", "-H", f"-I{tmp}/poison"] + [f"-I{d}" for d in include_dirs]
        done = subprocess.run(cmd + [src], capture_output=True, text=True)
        if done.returncode != 0:
            errors = [l for l in done.stderr.splitlines() if "error" in l and not l.startswith(".")]
            sys.exit("public_headers_check: the public headers do not compile alone:\n" + "\n".join(errors[:10]))
    # `-H` prints one line per include, dots for the depth; find what included each third-party file.
    stack, bad = [], []
    for line in done.stderr.splitlines():
        dots, _, path = line.partition(" ")
        if not dots or set(dots) != {"."}:
            continue
        path = os.path.normpath(path)
        del stack[len(dots) - 1:]
        stack.append(path)
        if any(path.startswith(d + os.sep) for d in include_dirs):
            continue
        parts = path.split(os.sep)
        folder = parts[3] if len(parts) > 4 and parts[1:3] == ["usr", "include"] else None
        if path.startswith("/usr/lib/gcc/") or folder is None or folder in STANDARD:
            continue
        if folder in DOCUMENTED:
            continue
        includer = next((p for p in reversed(stack[:-1]) if any(p.startswith(d) for d in include_dirs)), "?")
        bad.append(f"{path} (through {includer})")
    if bad:
        print("public headers include third-party headers:\n  " + "\n  ".join(sorted(set(bad))))
        return 1
    print(f"{len(headers)} public headers: standard library and glm only")
    return 0


if __name__ == "__main__":
    sys.exit(main())
