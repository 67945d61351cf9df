#!/usr/bin/env python3
"""Lists C++ and Python functions longer than a limit (issue 13: none over 80 lines).

  scripts/function_lengths.py [--max N] [paths...]   (default: apps core sim plugins python scripts)

A function's length is the count of lines from its signature to its closing brace (C++) or to its
last indented line (Python), comments and blank lines included. C++ functions are found by brace
matching on the text with strings and comments blanked: a body is a '{' whose preceding text ends
in ')' (with optional qualifiers, an initialiser list or a trailing return type), not a control
statement or a lambda inside another function. Exits 1 and lists the offenders when any exceeds N.
"""
import argparse
import ast
import os
import re
import sys

CPP_EXT = (".cpp", ".hpp", ".h", ".cc")
CONTROL_WORDS = {"if", "for", "while", "switch", "catch", "return", "sizeof", "decltype"}
# A constructor's initialiser list after its parameter list: ") : a_(x), b_{y}" -> ")".
INIT_LIST = re.compile(r"\)\s*(noexcept\s*)?:(?!:)\s*[\w:]+\s*[({][^;{}]*[)}]"
                       r"(\s*,\s*[\w:]+\s*[({][^;{}]*[)}])*\s*$")
QUALIFIERS = re.compile(r"\)\s*(const|noexcept|override|final|mutable|&|&&|\s|->\s*[\w:<>,\s*&]+)*$")


def blank_strings_and_comments(text):
    """The text with string/char literals and comments replaced by spaces (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (j + 1 - i))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def function_name(head):
    """The identifier before the parameter list of a signature's text, or None."""
    depth = 0
    for k in range(len(head) - 1, -1, -1):
        if head[k] == ")":
            depth += 1
        elif head[k] == "(":
            depth -= 1
            if depth == 0:
                m = re.search(r"([~\w:]+|operator\s*\S+)\s*$", head[:k])
                return m.group(1) if m else None
    return None


def cpp_functions(path):
    """(name, first line, line count) of each function body in a C++ file."""
    text = blank_strings_and_comments(open(path, encoding="utf-8", errors="replace").read())
    found, stack = [], []  # stack: (is a function, offset of its '{', name)
    for m in re.finditer(r"[{}]", text):
        if m.group() == "{":
            head = text[max(0, m.start() - 400):m.start()]
            head = INIT_LIST.sub(")", text[max(0, m.start() - 600):m.start()])
            in_function = any(entry[0] for entry in stack)
            is_fn = not in_function and QUALIFIERS.search(head.rstrip()) is not None
            name = function_name(head.rstrip()) if is_fn else None
            name = None if name in CONTROL_WORDS else name
            stack.append((bool(name), m.start(), name))
        elif stack:
            is_fn, start, name = stack.pop()
            if is_fn:
                first = text.count("\n", 0, sig_start(text, start)) + 1
                last = text.count("\n", 0, m.start()) + 1
                found.append((name, first, last - first + 1))
    return found


def sig_start(text, brace):
    """Offset of the first line of the signature ending at the '{' at offset brace."""
    depth, k = 0, brace - 1
    while k >= 0:
        if text[k] == ")":
            depth += 1
        elif text[k] == "(":
            depth -= 1
        elif depth == 0 and text[k] in ";}{":
            break
        k -= 1
    while k + 1 < brace and text[k + 1].isspace():
        k += 1
    return k + 1


def py_functions(path):
    """(name, first line, line count) of each function in a Python file."""
    tree = ast.parse(open(path, encoding="utf-8").read(), path)
    return [(node.name, node.lineno, node.end_lineno - node.lineno + 1)
            for node in ast.walk(tree)
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))]


def files_under(paths):
    for root in paths:
        if os.path.isfile(root):
            yield root
            continue
        for d, dirs, names in os.walk(root):
            dirs[:] = sorted(x for x in dirs if not x.startswith(".") and x != "__pycache__")
            for name in sorted(names):
                if name.endswith(CPP_EXT + (".py",)):
                    yield os.path.join(d, name)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max", type=int, default=80)
    parser.add_argument("paths", nargs="*", default=["apps", "core", "sim", "plugins", "python",
                                                     "scripts"])
    args = parser.parse_args()
    long = []
    for path in files_under([p for p in args.paths if os.path.exists(p)]):
        fns = py_functions(path) if path.endswith(".py") else cpp_functions(path)
        long += [(n, path, line, name) for name, line, n in fns if n > args.max]
    for n, path, line, name in sorted(long, reverse=True):
        print("%s:%d: %s is %d lines (limit %d)" % (path, line, name, n, args.max))
    return 1 if long else 0


if __name__ == "__main__":
    sys.exit(main())
