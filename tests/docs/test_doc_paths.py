#!/usr/bin/python3
"""Every repository path named in README.md and docs/*.md exists (file or folder).

A path is a word that starts with a top-level folder of the repository followed by '/'
(`scripts/report.py`, docs/notation.md, configs/bench/); words with a placeholder or pattern
(<name>, *, {a,b}, $VAR, ...) are not paths, nor is the file of an example message
(`configs/scenarios/x.yaml:14: key ...`). Prints each missing one as FILE:LINE: PATH and exits
1 if there is one.  test_doc_paths.py [ROOT]"""

import fnmatch
import os
import re
import sys
import tempfile

PLACEHOLDER = re.compile(r"[<>*{}$%\[\]|]|\.\.\.")


def ignored_top_folders(root):
    """Patterns of the top-level folders .gitignore names ("/results/", "/build*/"): outputs
    (results/ after `./scripts/bench`), whose paths in the docs are examples, not files."""
    path = os.path.join(root, ".gitignore")
    if not os.path.isfile(path):
        return []
    with open(path, encoding="utf-8") as f:
        lines = [ln.strip() for ln in f]
    return [ln.strip("/") for ln in lines if ln.startswith("/") and ln.endswith("/")]


def top_folders(root):
    ignored = ignored_top_folders(root) + [".git", "build*"]
    return sorted(n for n in os.listdir(root)
                  if os.path.isdir(os.path.join(root, n))
                  and not any(fnmatch.fnmatch(n, pat) for pat in ignored))


def named_paths(text, tops):
    """(line, path) of each repository path named in text."""
    word = re.compile(r"(?<![\w./-])((?:%s)/[^\s`'\"(),;:]*)" % "|".join(map(re.escape, tops)))
    for n, ln in enumerate(text.splitlines(), 1):
        for m in word.finditer(ln):
            p = m.group(1).rstrip(".")
            example = re.match(r":\d", ln[m.end():])   # FILE:LINE: of a message shown
            if not PLACEHOLDER.search(p) and not example:
                yield n, p


def missing(root):
    tops = top_folders(root)
    docs = ["README.md"] + sorted(os.path.join("docs", f) for f in os.listdir(os.path.join(root, "docs"))
                                  if f.endswith(".md"))
    for doc in docs:
        with open(os.path.join(root, doc), encoding="utf-8") as f:
            text = f.read()
        for n, p in named_paths(text, tops):
            if not os.path.exists(os.path.join(root, p)):
                yield "%s:%d: %s" % (doc, n, p)


def self_check():
    """The checker on a made-up tree: it names the one missing path, and only it."""
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, "docs"))
        os.makedirs(os.path.join(root, "scripts"))
        os.makedirs(os.path.join(root, "results"))  # an output folder, ignored by git
        with open(os.path.join(root, ".gitignore"), "w") as f:
            f.write("/results/\n")
        open(os.path.join(root, "scripts", "here.py"), "w").close()
        with open(os.path.join(root, "README.md"), "w") as f:
            f.write("Run `scripts/here.py`, see docs/gone.md, scripts/<name>.py and\n"
                    "    scripts/x.yaml:3: key 'a': expected a number; out: results/mine\n")
        open(os.path.join(root, "docs", "a.md"), "w").close()
        got = list(missing(root))
    return got == ["README.md:1: docs/gone.md"], got


def main(argv):
    ok, got = self_check()
    if not ok:
        print("the checker itself is wrong: on its test tree it found %s" % got)
        return 1
    root = argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                     "..", "..")
    bad = list(missing(os.path.normpath(root)))
    for b in bad:
        print(b)
    if bad:
        print("%d path(s) named in the docs do not exist" % len(bad))
        return 1
    print("every repository path named in README.md and docs/*.md exists")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
