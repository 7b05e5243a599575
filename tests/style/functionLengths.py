#!/usr/bin/env python3
"""Lists the functions of the project's C++ sources longer than a limit.

A function is a brace block at namespace or class level (depth 0 outside any
other function) whose opening is preceded by a closing parenthesis, possibly
followed by qualifiers or a constructor's initialiser list; its length is
counted from the line of its name to its closing brace. Lambdas and blocks
inside a function count toward the function that holds them.

Usage: functionLengths.py [--limit N] [--report] ROOT [FOLDER ...]
Exit status 1 when a function is longer than the limit (default 150 lines).
"""
import argparse
import os
import re
import sys

SUFFIXES = (".cpp", ".h", ".C", ".H")
HEAD = re.compile(r"([~\w:<>,]+)\s*\((.*)\)\s*([\w\s&]*|:.*)$")
CONTROL = re.compile(r"\b(if|for|while|switch|catch|do|else|try)\s*(\(|$)")


def strip_comments_and_strings(text):
    """The text with comments, string and character literals blanked, lines kept."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append('""' + "\n" * text.count("\n", i, j))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    """(name, first line, length) of each function body in a file."""
    text = strip_comments_and_strings(open(path, encoding="utf-8", errors="replace").read())
    found = []
    stack = []  # one entry per open brace: (name, first line) for a function body, else None
    in_function = 0  # how many entries of the stack lie inside a function body
    line = 1
    last_break = 0  # where the text before the next brace starts
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        elif c == "{":
            head = " ".join(text[last_break:i].split())
            m = HEAD.search(head) if in_function == 0 else None
            if m and not CONTROL.search(head) and "=" not in head.split("(")[0]:
                name_at = text.rfind(m.group(1), last_break, i)
                stack.append((m.group(1), line - text.count("\n", name_at, i)))
                in_function = 1
            else:
                stack.append(None)
                in_function += 1 if in_function else 0
            last_break = i + 1
        elif c in ";}":
            if c == "}" and stack:
                entry = stack.pop()
                if entry:
                    found.append((entry[0], entry[1], line - entry[1] + 1))
                    in_function = 0
                elif in_function:
                    in_function -= 1
            last_break = i + 1
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--limit", type=int, default=150)
    parser.add_argument("--report", action="store_true", help="list the 20 longest too")
    parser.add_argument("root")
    parser.add_argument("folders", nargs="*", default=["applications", "src", "lbmReference"])
    args = parser.parse_args()
    rows = []
    for folder in args.folders:
        for dirpath, _, names in os.walk(os.path.join(args.root, folder)):
            if "lnInclude" in dirpath or "/Make/" in dirpath + "/":
                continue
            for name in sorted(names):
                if name.endswith(SUFFIXES):
                    path = os.path.join(dirpath, name)
                    for fn, first, length in functions(path):
                        rows.append((length, os.path.relpath(path, args.root), first, fn))
    rows.sort(reverse=True)
    if args.report:
        for length, path, first, fn in rows[:20]:
            print(f"{length:5d}  {path}:{first}  {fn}")
    over = [r for r in rows if r[0] > args.limit]
    for length, path, first, fn in over:
        print(f"{path}:{first}: {fn} is {length} lines, over the limit of {args.limit}")
    print(f"{len(rows)} functions read, {len(over)} over {args.limit} lines")
    return 1 if over else 0


if __name__ == "__main__":
    sys.exit(main())
