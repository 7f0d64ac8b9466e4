#!/usr/bin/env python3
"""Lists the function definitions in C++ sources longer than a limit that have no reason at their top.

The developers' rule: no library function over about 60 lines without a reason written at its top. A reason is a
comment directly above the definition containing "One function:" or "Kept whole:" (a long function kept whole on
purpose, e.g. "// One function: the Nelder-Mead steps in sequence, ..."). A function's length runs from the first
line of its declaration (template, return type) to its closing brace; lambdas and local classes count with the
function that holds them. The C++ is read by brace matching after blanking comments, literals and preprocessor
lines, which is enough for this project's code (not a C++ parser). Exit status 1 when a long function has no reason.

usage: python3 scripts/long_functions.py [--limit 60] [--all] src
"""
import argparse
import pathlib
import re
import sys

REASONS = ("One function:", "Kept whole:")
QUALIFIERS = re.compile(r"^(\s|const\b|noexcept\b(\s*\([^()]*\))?|override\b|final\b|mutable\b|&&?|->[^;{}=]*)*$")


def blank_out(text):
    """The source with comments, string and character literals and preprocessor lines replaced by spaces; line
    breaks are kept, so offsets and line numbers stay those of the file."""
    out = list(text)
    i, n = 0, len(text)

    def blank(a, b):
        for k in range(a, b):
            if out[k] != "\n":
                out[k] = " "

    line_start = True
    while i < n:
        c = text[i]
        if line_start and c == "#":
            j = i
            while j < n and not (text[j] == "\n" and text[j - 1] != "\\"):
                j += 1
            blank(i, j)
            i = j
            continue
        if c == "\n":
            line_start = True
            i += 1
            continue
        if not c.isspace():
            line_start = False
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            blank(i, j)
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            blank(i, j)
            i = j
        elif c == "R" and text.startswith('"', i + 1) and not (i > 0 and (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            blank(i, j)
            i = j
        elif c == '"' or (c == "'" and not (i > 0 and text[i - 1].isalnum() and i + 1 < n and text[i + 1].isalnum())):
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            blank(i, j + 1)
            i = j + 1
        else:
            i += 1
    return "".join(out)


def matching(code, open_at):
    depth = 0
    for k in range(open_at, len(code)):
        if code[k] == "{":
            depth += 1
        elif code[k] == "}":
            depth -= 1
            if depth == 0:
                return k
    return len(code) - 1


def after_last_paren(head):
    """The text after the last ')' that closes at parenthesis depth 0, or None when the head has no parentheses."""
    depth, last = 0, None
    for k, c in enumerate(head):
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
            if depth == 0:
                last = k
    return None if last is None else head[last + 1:]


def kind_of(head):
    """'scope' for namespace, class and extern blocks, 'function', 'init' (a constructor whose initialiser list
    uses braces: the body comes later), or 'other'."""
    h = re.sub(r"^\s*template\s*<.*?>\s*", "", " ".join(head.split()))
    if re.match(r"(inline\s+)?namespace\b|extern\b", h):
        return "scope"
    if re.search(r"\b(class|struct|union)\b[^()=]*$", h) and "enum" not in h:
        return "scope"
    if "=" in re.sub(r"operator\s*(==|!=|<=|>=|=)", "", h.split("(")[0]) or re.match(r"(if|for|while|switch)\b", h):
        return "other"
    tail = after_last_paren(h)
    if tail is None:
        return "other"
    if QUALIFIERS.match(tail):
        return "function"
    if re.match(r"^\s*(noexcept\s*)?:", tail):
        return "init" if re.search(r"[\w>]\s*$", tail) else "function"
    return "other"


def body_after_initialisers(code, first):
    """The opening brace of a constructor's body when its initialiser list has brace initialisers."""
    k = first
    while True:
        k = matching(code, k) + 1
        rest = code[k:]
        nxt = len(rest) - len(rest.lstrip())
        if k + nxt < len(code) and code[k + nxt] == "{":
            return k + nxt
        brace = code.find("{", k)
        between = code[k:brace]
        if re.search(r"[\w>]\s*$", between):
            k = brace
            continue
        return brace


def functions(path):
    text = path.read_text(encoding="utf-8", errors="replace")
    code = blank_out(text)
    line_of = lambda offset: text.count("\n", 0, offset) + 1
    found = []

    def scan(start, stop):
        last = start
        k = start
        while k < stop:
            c = code[k]
            if c in ";}":
                last = k + 1
            elif c == "{":
                kind = kind_of(code[last:k])
                if kind == "init":
                    k = body_after_initialisers(code, k)
                    kind = "function"
                end = matching(code, k)
                if kind == "scope":
                    scan(k + 1, end)
                elif kind == "function":
                    head = code[last:k]
                    first = last + len(head) - len(head.lstrip())
                    name = re.findall(r"([~\w:]+(?:operator\s*[^\s(]+)?)\s*\(", " ".join(code[first:k].split()))
                    found.append((line_of(first), line_of(end), name[0] if name else "?"))
                k = end
                last = k + 1
            k += 1

    scan(0, len(code))
    lines = text.split("\n")
    for first, last, name in found:
        k = first - 2
        comment = []
        while k >= 0 and lines[k].lstrip().startswith(("//", "/*", "*")):
            comment.insert(0, lines[k])
            k -= 1
        yield first, last - first + 1, name, any(reason in "\n".join(comment) for reason in REASONS)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--limit", type=int, default=60)
    parser.add_argument("--all", action="store_true", help="list the long functions with a reason too")
    parser.add_argument("paths", nargs="+")
    args = parser.parse_args()
    files = []
    for p in map(pathlib.Path, args.paths):
        files += sorted(q for q in p.rglob("*") if q.suffix in (".cpp", ".hpp", ".h", ".cc")) if p.is_dir() else [p]
    missing = 0
    for f in files:
        for line, length, name, reason in functions(f):
            if length > args.limit and (args.all or not reason):
                print(f"{f}:{line}: {name} {length} lines, {'reason at its top' if reason else 'NO REASON'}")
                missing += not reason
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
