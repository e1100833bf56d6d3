#!/usr/bin/env python3
"""Checks that every public declaration of the project's VTK classes has a documentation comment.

    check_header_docs.py [SOURCE_ROOT [HEADER ...]]

SOURCE_ROOT defaults to two folders above this script; HEADERs (paths under SOURCE_ROOT) default
to every vtk*.h of the MODULE_FOLDERS below. A class header must open with a ``/** @class vtkX @brief ... */`` block
naming its exported class (a header of functions in a namespace, with ``@file`` and ``@brief``),
and every declaration of the class's ``public:`` sections (of the namespace, for the latter) must
be documented, as VTK 9.2's own headers are:

* directly preceded by a comment line (``///``, ``//``, or the end of a ``/** ... */`` block;
  preprocessor lines such as ``#if !defined(__VTK_WRAP__)`` in between are skipped), or
* followed on its own line by a ``///<`` comment, or
* inside a ``///@{ ... ///@}`` group whose first line is a comment (VTK's Set/Get pairs).

A declaration is a method declaration or definition, a macro call such as
``vtkSetClampMacro(...)``, an enum, a ``using``; it runs until its ``;`` or until its ``{...}``
body closes. Prints ``FILE:LINE: <declaration> has no documentation comment`` for each
undocumented one and exits 1; exits 0 printing how many declarations it checked in how many
headers. Python 3 standard library only.
"""

import pathlib
import re
import sys

# The folders of the VTK modules (Filters, Rendering, the ParaView representation): every vtk*.h
# there is checked. A header with an exported class must document it ("class"); one without
# (functions in a namespace, private helpers) opens with @file and @brief ("file").
MODULE_FOLDERS = ["Filters", "Rendering", "Plugin/Representations"]


GROUP_OPEN = re.compile(r"^\s*(///|//!|/\*\*|/\*!)\s*[@\\]\{\s*(\*/)?\s*$")
GROUP_CLOSE = re.compile(r"^\s*(///|//!|/\*\*|/\*!)\s*[@\\]\}\s*(\*/)?\s*$")
TRAILING_DOC = re.compile(r"(///<|//!<|/\*\*<|/\*!<)")
ACCESS = re.compile(r"^\s*(public|protected|private)\s*:\s*$")
EXPORTED_CLASS = re.compile(r"^\s*class\s+VTK\w*_EXPORT\s+(\w+)\b")
NAMESPACE = re.compile(r"^\s*namespace\s+(\w+)\s*(\{)?\s*$")
MACRO_CALL = re.compile(r"^\s*[A-Za-z_]\w*Macro\s*\(")
TYPE_DECLARATION = re.compile(r"^\s*(typedef\s+)?(enum|struct|class|union)\b")


class Line:
    """A line of a header: its code (comments and literals blanked) and what kind of comment."""

    def __init__(self, number, text, code):
        self.number = number  # from 1
        self.text = text
        self.code = code
        has_comment = text.strip() != "" and code.strip() == ""
        self.blank = text.strip() == ""
        self.preprocessor = code.lstrip().startswith("#")
        self.group_open = bool(GROUP_OPEN.match(text))
        self.group_close = bool(GROUP_CLOSE.match(text))
        # A comment line that documents: not a group marker.
        self.doc = has_comment and not self.group_open and not self.group_close
        self.trailing_doc = bool(TRAILING_DOC.search(text)) and code.strip() != ""


def split_lines(text):
    """The header's lines, with comments, strings and characters blanked out of their code."""
    lines = []
    in_block = False
    continued_preprocessor = False
    for number, raw in enumerate(text.splitlines(), start=1):
        code = []
        i = 0
        while i < len(raw):
            if in_block:
                end = raw.find("*/", i)
                if end < 0:
                    i = len(raw)
                else:
                    in_block = False
                    i = end + 2
                continue
            c = raw[i]
            if raw.startswith("//", i):
                break
            if raw.startswith("/*", i):
                in_block = True
                i += 2
                continue
            if c in "\"'":
                # A literal: kept as an empty one, so that braces inside it do not count.
                j = i + 1
                while j < len(raw) and raw[j] != c:
                    j += 2 if raw[j] == "\\" else 1
                code.append(c + c)
                i = j + 1
                continue
            code.append(c)
            i += 1
        line = Line(number, raw, "".join(code))
        if continued_preprocessor:
            line.preprocessor = True
        continued_preprocessor = line.preprocessor and raw.rstrip().endswith("\\")
        lines.append(line)
    return lines


def top_block(lines):
    """The text of the first comment of the header, when it is a /** ... */ block before any code."""
    for i, line in enumerate(lines):
        if line.blank:
            continue
        if not line.text.lstrip().startswith("/**"):
            return ""
        block = []
        for other in lines[i:]:
            block.append(other.text)
            if "*/" in other.text:
                break
        return "\n".join(block)
    return ""


def find_body(lines, start):
    """(first, last): the indices of the lines inside the braces that open at or after `start`.

    The body holds lines first..last-1; lines[last] holds the closing brace. The opening brace
    must be alone on its line or end the line of `start`, as the headers write them.
    """
    depth = 0
    first = None
    for i in range(start, len(lines)):
        for c in lines[i].code:
            if c == "{":
                depth += 1
                if depth == 1 and first is None:
                    first = i + 1
            elif c == "}":
                depth -= 1
                if depth == 0 and first is not None:
                    return first, i
    raise ValueError(f"line {lines[start].number}: the braces opened here never close")


def declaration_end(lines, i):
    """The index of the last line of the declaration that starts at line i."""
    parens = 0
    braces = 0
    text = ""
    type_declaration = bool(TYPE_DECLARATION.match(lines[i].code))
    for j in range(i, len(lines)):
        code = lines[j].code
        for k, c in enumerate(code):
            text += c
            if c == "(":
                parens += 1
            elif c == ")":
                parens -= 1
                # A macro call without its ';' (VTK's macros allow it) ends with its line.
                if parens == 0 and braces == 0 and MACRO_CALL.match(text) and code[k + 1 :].strip() == "":
                    return j
            elif c == "{":
                # An initializer (= {...}) or a type's body must be followed by its ';'.
                if braces == 0 and "=" in text[:-1].split("(")[0]:
                    type_declaration = True
                braces += 1
            elif c == "}":
                braces -= 1
                if braces == 0 and parens == 0 and not type_declaration:
                    return j
            elif c == ";" and parens == 0 and braces == 0:
                return j
        text += " "
    raise ValueError(f"line {lines[i].number}: the declaration starting here never ends")


def summary(lines, first, last):
    """A declaration in one line, without its body, for the report."""
    text = " ".join(line.code.strip() for line in lines[first : last + 1])
    text = re.sub(r"\s+", " ", text)
    body = text.find("{")
    if body > 0 and not TYPE_DECLARATION.match(text):
        text = text[:body].rstrip()
    elif body > 0:
        text = text[:body].rstrip() + " {...}"
    return text if len(text) <= 90 else text[:87] + "..."


def check_scope(lines, first, last, starts_public, problems, path):
    """Checks the declarations of lines[first:last]; returns how many were public."""
    public = starts_public
    groups = []  # per open ///@{: whether it opens with a comment
    checked = 0
    previous = None  # the last line that was not a preprocessor line
    i = first
    while i < last:
        line = lines[i]
        if line.preprocessor:
            i += 1
            continue
        if line.group_open:
            following = next((o for o in lines[i + 1 : last] if not o.preprocessor and not o.blank), None)
            groups.append(bool(following and following.doc))
        elif line.group_close:
            if groups:
                groups.pop()
            else:
                problems.append(f"{path}:{line.number}: ///@}} closes no group")
        elif ACCESS.match(line.code):
            public = ACCESS.match(line.code).group(1) == "public"
        elif line.code.strip() != "":
            end = declaration_end(lines, i)
            if end >= last:
                raise ValueError(f"line {line.number}: the declaration runs past the end of its scope")
            if public:
                checked += 1
                documented = (
                    (previous is not None and previous.doc)
                    or any(o.trailing_doc for o in lines[i : end + 1])
                    or (groups and groups[-1])
                )
                if not documented:
                    problems.append(f"{path}:{line.number}: {summary(lines, i, end)} has no documentation comment")
            previous = lines[end]
            i = end + 1
            continue
        previous = line
        i += 1
    if groups:
        problems.append(f"{path}: a ///@{{ group is never closed")
    return checked


def check_header(root, relative, problems):
    """Checks one header; returns how many public declarations it holds."""
    path = root / relative
    try:
        lines = split_lines(path.read_text(encoding="utf-8"))
    except OSError as error:
        problems.append(f"{relative}:1: cannot be read ({error.strerror})")
        return 0
    block = top_block(lines)
    match = next((EXPORTED_CLASS.match(line.code) for line in lines if EXPORTED_CLASS.match(line.code)), None)
    if match:
        name = match.group(1)
        if not re.search(r"[@\\]class\s+" + re.escape(name) + r"\b", block) or not re.search(r"[@\\]brief\s+\S", block):
            problems.append(f"{relative}:1: the header does not open with a /** @class {name} @brief ... */ block")
        start = next(i for i, line in enumerate(lines) if EXPORTED_CLASS.match(line.code))
        first, last = find_body(lines, start)
        return check_scope(lines, first, last, False, problems, relative)
    if not re.search(r"[@\\]file\b", block) or not re.search(r"[@\\]brief\s+\S", block):
        problems.append(f"{relative}:1: the header does not open with a /** @file ... @brief ... */ block")
    checked = 0
    i = 0
    while i < len(lines):
        if NAMESPACE.match(lines[i].code):
            first, last = find_body(lines, i)
            checked += check_scope(lines, first, last, True, problems, relative)
            i = last + 1
        else:
            i += 1
    return checked


def main(argv):
    root = pathlib.Path(argv[1]) if len(argv) > 1 else pathlib.Path(__file__).resolve().parents[2]
    chosen = argv[2:] or sorted(str(path.relative_to(root)) for folder in MODULE_FOLDERS
                                for path in (root / folder).glob("vtk*.h"))
    if not chosen:
        print(f"check_header_docs: no vtk*.h under {root}", file=sys.stderr)
        return 1
    problems = []
    checked = 0
    for relative in chosen:
        try:
            checked += check_header(root, relative, problems)
        except ValueError as error:
            problems.append(f"{relative}:{error}")
    for problem in problems:
        print(problem)
    if problems:
        print(f"check_header_docs: {len(problems)} problem(s) in {len(chosen)} headers", file=sys.stderr)
        return 1
    print(f"check_header_docs: {checked} public declarations documented in {len(chosen)} headers")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
