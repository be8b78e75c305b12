#!/usr/bin/python3
"""Lists the C++ functions in the given folders whose bodies are longer than a limit.

usage: scripts/long_functions.py [--max-lines 80] DIR...

A function body is a brace block that is not inside another function and whose header
(the text since the last ';', '{' or '}') has a parameter list and is not a namespace,
class, struct, enum, union or initialiser. Comments, string and character literals
(raw strings included) are blanked first so that their braces do not count. Prints one
line per long function, longest first, then a count; exits 1 when there is any, so the
test command fails on a new one (docs/architecture.md, "Code conventions").
"""
import argparse
import os
import re
import sys

SCOPE = re.compile(r'\b(namespace|class|struct|enum|union)\b[^()]*$|extern\s+"C"')
LITERALS = re.compile(
    r'R"(?P<delim>[^(\s]*)\((?:.|\n)*?\)(?P=delim)"'  # raw string
    r'|"(?:\\.|[^"\\\n])*"'                              # string
    r"|'(?:\\.|[^'\\\n])+'"                              # character
    r'|/\*(?:.|\n)*?\*/'                                 # block comment
    r'|//[^\n]*')                                        # line comment


def blank(match):
    """Keeps a literal's or comment's line breaks so that line numbers stay right."""
    return '""' + "\n" * match.group(0).count("\n")


def long_functions(path, max_lines):
    text = LITERALS.sub(blank, open(path, encoding="utf-8", errors="replace").read())
    found, stack, header, line = [], [], "", 1
    for ch in text:
        if ch == "\n":
            line += 1
            header += " "
        elif ch == "{":
            head = " ".join(header.split())
            in_function = any(kind == "function" for kind, _ in stack)
            if SCOPE.search(head):
                kind = "scope"
            elif not in_function and ")" in head and not head.endswith("="):
                kind = "function"
            else:
                kind = "block"
            stack.append((kind, line))
            header = ""
        elif ch == "}":
            if stack:
                kind, start = stack.pop()
                length = line - start + 1
                if kind == "function" and length > max_lines:
                    found.append((length, "%s:%d" % (path, start)))
            header = ""
        elif ch == ";":
            header = ""
        else:
            header += ch
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-lines", type=int, default=80)
    parser.add_argument("dirs", nargs="+")
    args = parser.parse_args()
    found = []
    for root in args.dirs:
        for folder, _, files in sorted(os.walk(root)):
            for name in sorted(files):
                if name.endswith((".cpp", ".cc", ".h", ".hpp")):
                    found += long_functions(os.path.join(folder, name), args.max_lines)
    for length, where in sorted(found, reverse=True):
        print("%5d lines  %s" % (length, where))
    print("%d functions over %d lines" % (len(found), args.max_lines))
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
