#!/usr/bin/python3
"""Lists the C++ source files over a line limit and the functions over a length limit.

The project's aim is no source file over ~400 lines and no function over ~80 (docs/DEVELOPING.md).
Functions are found by brace matching on the text with comments, strings and preprocessor lines
blanked out: a `{` whose preceding text ends in `)` (after trailing qualifiers such as `const`,
`override`, `noexcept` or a trailing return type) and is not `if`/`for`/`while`/`switch`/`catch`
opens a function or lambda body. Bodies nested in a function count towards it, so a long lambda
inside a function is reported with its enclosing function; lambdas outside any function (command
registrations) are reported on their own. A function's length runs from its opening brace line to
its closing brace line.

Usage: scripts/long_functions.py [--file-limit N] [--function-limit N] [--strict] [paths...]
(default paths: the tracked C++ files of the repository). Exit 0, or 1 with --strict when anything
is listed.
"""
import argparse
import os
import re
import subprocess
import sys

CPP_SUFFIXES = (".cpp", ".cc", ".h", ".hpp")
CONTROL_WORDS = {"if", "for", "while", "switch", "catch", "return", "sizeof", "decltype", "alignof"}
QUALIFIER_WORDS = ("const", "override", "final", "noexcept", "mutable", "&&", "&")
TRAILING_RETURN = re.compile(r"->\s*[\w:<>,\s*&]+$")
INIT_LIST = re.compile(r"\)\s*(?:noexcept\s*)?:(?!:)")


def blank(text):
    """Comments, string and character literals and preprocessor lines replaced by spaces
    (newlines kept, so offsets and line numbers stay)."""
    out = []
    i, n = 0, len(text)
    at_line_start = True
    while i < n:
        c = text[i]
        if at_line_start and c in " \t":
            out.append(c)
            i += 1
            continue
        if at_line_start and c == "#":
            # Preprocessor line, with its continuations.
            while i < n and text[i] != "\n":
                if text[i] == "\\" and i + 1 < n and text[i + 1] == "\n":
                    out.append(" \n")
                    i += 2
                    continue
                out.append(" ")
                i += 1
            continue
        at_line_start = False
        if c == "\n":
            at_line_start = True
            out.append(c)
            i += 1
        elif text.startswith("//", i):
            while i < n and text[i] != "\n":
                out.append(" ")
                i += 1
        elif text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.append(re.sub(r"[^\n]", " ", text[i:end]))
            i = end
        elif c == "R" and text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            close = ")" + m.group(1) + '"'
            end = text.find(close, i + m.end())
            end = n if end < 0 else end + len(close)
            out.append('""' + re.sub(r"[^\n]", " ", text[i + 2:end]))
            i = end
        elif c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():
                out.append(c)  # digit separator (1'000)
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + " " * (j - i - 2) + c if j - i >= 2 else text[i:j])
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def opens_function(prefix):
    """Name of the function whose body a `{` after `prefix` opens, or None."""
    head = prefix.rstrip()
    m = INIT_LIST.search(head)
    if m:
        # Constructor `Foo(...) : a_(x), b_(y) {`: the parameter list ends before the colon.
        head = head[: m.start() + 1]
    while True:
        head = TRAILING_RETURN.sub("", head).rstrip()
        word = next((w for w in QUALIFIER_WORDS if head.endswith(w)), None)
        if word is None:
            break
        head = head[: -len(word)].rstrip()
    if not head.endswith(")"):
        return None
    depth = 0
    for k in range(len(head) - 1, -1, -1):
        if head[k] == ")":
            depth += 1
        elif head[k] == "(":
            depth -= 1
            if depth == 0:
                before = head[:k].rstrip()
                if before.endswith("]"):
                    return "lambda"
                word = re.search(r"(operator\s*\S+|[~\w:<>]+)\s*$", before)
                if not word or word.group(1).split("::")[-1] in CONTROL_WORDS:
                    return None
                return word.group(1)
    return None


def functions(text):
    """(name, first line, last line) of every outermost function or lambda body."""
    code = blank(text)
    found = []
    stack = []  # per open brace: True when it (or an enclosing brace) is a function body
    start_line = {}
    last_boundary = 0
    line = 1
    for i, c in enumerate(code):
        if c == "\n":
            line += 1
        elif c == "{":
            inside = bool(stack) and stack[-1]
            if inside:
                stack.append(True)
            else:
                name = opens_function(code[last_boundary:i])
                stack.append(name is not None)
                if name is not None:
                    start_line[len(stack)] = (name, line)
            last_boundary = i + 1
        elif c == "}":
            if stack:
                depth = len(stack)
                is_fn = stack.pop()
                if is_fn and depth in start_line and (not stack or not stack[-1]):
                    name, first = start_line.pop(depth)
                    found.append((name, first, line))
            last_boundary = i + 1
        elif c == ";":
            last_boundary = i + 1
    return found


def tracked_files(root):
    out = subprocess.run(["git", "-C", root, "ls-files"], capture_output=True, text=True, check=True).stdout
    return [os.path.join(root, p) for p in out.split() if p.endswith(CPP_SUFFIXES)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--file-limit", type=int, default=400)
    ap.add_argument("--function-limit", type=int, default=80)
    ap.add_argument("--strict", action="store_true", help="exit 1 when anything is listed")
    ap.add_argument("paths", nargs="*")
    args = ap.parse_args()
    root = subprocess.run(["git", "rev-parse", "--show-toplevel"], capture_output=True, text=True,
                          cwd=os.path.dirname(os.path.abspath(__file__))).stdout.strip()
    paths = args.paths or tracked_files(root)
    long_files, long_functions = [], []
    for path in sorted(paths):
        with open(path, encoding="utf-8", errors="replace") as f:
            text = f.read()
        rel = os.path.relpath(path, root) if root else path
        lines = text.count("\n") + (0 if text.endswith("\n") or not text else 1)
        if lines > args.file_limit:
            long_files.append((lines, rel))
        for name, first, last in functions(text):
            length = last - first + 1
            if length > args.function_limit:
                long_functions.append((length, rel, first, name))
    print(f"files over {args.file_limit} lines: {len(long_files)}")
    for lines, rel in sorted(long_files, reverse=True):
        print(f"  {lines:5d}  {rel}")
    print(f"functions over {args.function_limit} lines: {len(long_functions)}")
    for length, rel, first, name in sorted(long_functions, reverse=True):
        print(f"  {length:5d}  {rel}:{first}  {name}")
    return 1 if args.strict and (long_files or long_functions) else 0


if __name__ == "__main__":
    sys.exit(main())
