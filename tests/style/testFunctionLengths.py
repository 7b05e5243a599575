#!/usr/bin/env python3
"""The function-length checker on made-up sources: it must find a long
function (free, member, constructor with an initialiser list), count its lines,
and not mistake control blocks, lambdas, classes or namespaces for functions."""
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from functionLengths import functions  # noqa: E402

SOURCE = """
namespace fines
{
struct Box
{
    int size() const { return 1; }
};
int shortOne(int a)
{
    if (a > 0) { return 1; }
    const char* s = "{ not a brace";
    return 0;
}
Foo::Foo(int n)
:
    n_(n)
{
BODY}
} // namespace fines
"""


def main():
    body = "".join(f"    auto f{i} = [&]() {{ return {i}; }};\n" for i in range(200))
    with tempfile.TemporaryDirectory() as d:
        os.makedirs(os.path.join(d, "src"))
        path = os.path.join(d, "src", "a.cpp")
        with open(path, "w") as f:
            f.write(SOURCE.replace("BODY", body))
        found = {name: (first, length) for name, first, length in functions(path)}
        expected = {"size": (6, 1), "shortOne": (8, 6), "Foo::Foo": (14, 205)}
        if found != expected:
            print(f"FAILED: found {found}, expected {expected}")
            return 1
        run = subprocess.run([sys.executable, os.path.join(HERE, "functionLengths.py"), d, "src"],
                             capture_output=True, text=True)
        if run.returncode != 1 or "Foo::Foo is 205 lines" not in run.stdout:
            print(f"FAILED: exit {run.returncode}, output:\n{run.stdout}{run.stderr}")
            return 1
    print("passed: 3 functions found with their lengths, the long one reported")
    return 0


if __name__ == "__main__":
    sys.exit(main())
