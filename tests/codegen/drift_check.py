#!/usr/bin/env python3
"""Fails when the committed generated code differs from a fresh generation.

Same SymPy version as the committed files: the text must be identical. Another SymPy version
(its printing and term order differ): the fresh generation is compiled in its own namespace and
every function is compared numerically with the committed one at random points, failing on any
difference beyond round-off. Exit code 77 (CTest: skipped) when SymPy is missing.
"""
import argparse
import difflib
import os
import re
import subprocess
import sys

try:
    import sympy
except ImportError:
    print("SKIPPED: this Python has no SymPy; install python3-sympy to check codegen drift")
    sys.exit(77)

ap = argparse.ArgumentParser()
ap.add_argument("--repo", required=True)
ap.add_argument("--work", required=True)
ap.add_argument("--cxx", required=True)
ap.add_argument("--eigen", required=True)
ap.add_argument("--lib", required=True, help="built libpedipulation (holds the committed code)")
ap.add_argument("--force-numeric", action="store_true")
args = ap.parse_args()

gen = os.path.join(args.repo, "codegen", "generate.py")
info = open(os.path.join(args.repo, "include/pedi/generated/codegen_info.hpp")).read()
committed = re.search(r'kSympyVersion = "([0-9.]+)"', info).group(1)
print(f"committed files: SymPy {committed}; this interpreter ({sys.executable}): SymPy "
      f"{sympy.__version__}")


def generated_files(root):
    out = {}
    for sub in ("include/pedi/generated", "src/generated"):
        d = os.path.join(root, sub)
        if os.path.isdir(d):
            for f in sorted(os.listdir(d)):
                out[f"{sub}/{f}"] = open(os.path.join(d, f)).read()
    return out


if committed == sympy.__version__ and not args.force_numeric:
    fresh_root = os.path.join(args.work, "text")
    subprocess.run([sys.executable, gen, "--out", fresh_root], check=True, stdout=subprocess.DEVNULL)
    a, b = generated_files(args.repo), generated_files(fresh_root)
    bad = sorted(set(a) ^ set(b)) + [k for k in sorted(set(a) & set(b)) if a[k] != b[k]]
    for k in bad:
        print(f"DRIFT: {k}")
        if k in a and k in b:
            diff = difflib.unified_diff(a[k].splitlines(), b[k].splitlines(), "committed", "fresh",
                                        lineterm="", n=1)
            for line in list(diff)[:20]:
                print("   " + line)
    if bad:
        print("FAILED: committed generated code differs from codegen/; run "
              "`cmake --build build --target codegen` and commit the result")
        sys.exit(1)
    print(f"OK: {len(a)} generated files identical to a fresh generation")
    sys.exit(0)

# Different SymPy: numeric comparison of every function.
fresh_root = os.path.join(args.work, "numeric")
subprocess.run([sys.executable, gen, "--out", fresh_root, "--namespace", "pedi::generated_fresh"],
               check=True, stdout=subprocess.DEVNULL)
here = os.path.dirname(os.path.abspath(__file__))
fresh_srcs = [os.path.join(fresh_root, "src/generated", f)
              for f in sorted(os.listdir(os.path.join(fresh_root, "src/generated")))]
exe = os.path.join(args.work, "drift_numeric")
objs = []
for src, inc in [(os.path.join(here, "drift_numeric_main.cpp"), os.path.join(args.repo, "include")),
                 (os.path.join(here, "drift_numeric_fresh.cpp"), os.path.join(fresh_root, "include"))] + [
        (s, os.path.join(fresh_root, "include")) for s in fresh_srcs]:
    obj = os.path.join(args.work, os.path.basename(src) + ".o")
    subprocess.run([args.cxx, "-std=c++17", "-O1", "-c", src, "-o", obj, "-I", inc, "-I", args.eigen,
                    "-I", os.path.join(args.repo, "tests"), "-I", os.path.join(args.repo, "src")],
                   check=True)
    objs.append(obj)
subprocess.run([args.cxx] + objs + ["-o", exe, args.lib, "-Wl,-rpath," + os.path.dirname(args.lib)],
               check=True)
r = subprocess.run([exe])
sys.exit(r.returncode)
