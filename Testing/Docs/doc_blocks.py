"""The code blocks and links of the README and docs/, as the documentation tests read them.

A fenced block's language says what it is, and an HTML comment on the line just above it
(invisible on GitHub) may say how the test treats it:

* ```sh``` and ```python```: a command or a script, run from the page's folder;
  ``<!-- with: pvbatch -->`` runs a Python block with pvbatch instead of python3,
  ``<!-- continues -->`` runs it after the page's Python block above it (a pipeline told in parts);
* ``<!-- needs data -->``: a command or script that reads ../shared/data (SVX_DATA_DIR), run
  where it is present;
* ``<!-- not run: REASON -->``: not run, for the reason given (installs packages, takes an hour);
* ``<!-- file: NAME -->``: the block is a file (a transfer function, say) written as NAME into
  the page's folder, for the blocks below it;
* ``<!-- excerpt: PATH -->``: its lines are lines of PATH (a file of the repository), in order;
* ``<!-- synopsis -->``: a usage synopsis: each line that starts ``svx COMMAND`` names options
  that ``svx COMMAND --help`` must list;
* ```text```: what a command prints, or a figure in characters: never run.

Any other block, a command or a script without a language, is an error: a newcomer's example
that nothing runs drifts from the code.
"""

import dataclasses
import pathlib
import re

RUNNABLE = {"sh", "python"}
MARKERS = ("not run", "file", "excerpt", "synopsis", "with", "continues", "needs data")


@dataclasses.dataclass
class Block:
    page: pathlib.Path
    line: int  # of the opening fence, from 1
    language: str
    text: str
    marker: str = ""  # one of MARKERS, or ""
    value: str = ""  # what follows the marker's colon

    def where(self):
        return f"{self.page.name}:{self.line}"


MARKER = re.compile(r"^<!--\s*(" + "|".join(MARKERS) + r")\s*(?::\s*(.*?))?\s*-->$")
FENCE = re.compile(r"^(\s*)```\s*([A-Za-z0-9_+-]*)\s*$")


def blocks(page):
    """Every fenced block of a Markdown page, with the marker above it."""
    lines = page.read_text(encoding="utf-8").splitlines()
    found = []
    i = 0
    while i < len(lines):
        opening = FENCE.match(lines[i])
        if not opening:
            i += 1
            continue
        indent, language = opening.group(1), opening.group(2)
        start = i
        body = []
        i += 1
        while i < len(lines) and lines[i].strip() != "```":
            body.append(lines[i][len(indent):] if lines[i].startswith(indent) else lines[i])
            i += 1
        if i == len(lines):
            raise ValueError(f"{page.name}:{start + 1}: a code block is never closed")
        block = Block(page, start + 1, language, "\n".join(body) + "\n")
        above = lines[start - 1].strip() if start > 0 else ""
        marker = MARKER.match(above)
        if marker:
            block.marker, block.value = marker.group(1), marker.group(2) or ""
        found.append(block)
        i += 1
    return found


def problem(block):
    """Why a block is not acceptable as it stands, or None."""
    if block.marker == "not run":
        return None if block.value else f"{block.where()}: 'not run' needs a reason"
    if block.marker in ("file", "excerpt"):
        return None if block.value else f"{block.where()}: '{block.marker}' needs a path"
    if block.marker == "synopsis":
        return None
    if block.language == "text":
        return None if not block.marker else f"{block.where()}: a text block is never run"
    if block.language in RUNNABLE:
        if block.marker == "needs data" and block.language != "sh":
            return f"{block.where()}: only sh blocks are marked 'needs data'"
        if block.marker == "with" and (block.language != "python" or block.value != "pvbatch"):
            return f"{block.where()}: only Python blocks run 'with: pvbatch'"
        return None
    return (f"{block.where()}: a ```{block.language or ''}``` block is neither run (sh, python) nor "
            "marked (not run, file, excerpt, synopsis) nor output (text)")


def slug(heading):
    """The anchor GitHub gives a heading."""
    text = re.sub(r"[`*_]|<[^>]*>", "", heading.strip().lower())
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", text)
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def anchors(page):
    seen = {}
    result = set()
    in_block = False
    for line in page.read_text(encoding="utf-8").splitlines():
        if FENCE.match(line) or (in_block and line.strip() == "```"):
            in_block = not in_block
            continue
        if in_block:
            continue
        heading = re.match(r"^#{1,6}\s+(.*)$", line)
        if heading:
            base = slug(heading.group(1))
            count = seen.get(base, 0)
            seen[base] = count + 1
            result.add(base if count == 0 else f"{base}-{count}")
    return result


LINK = re.compile(r"!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")


def links(page):
    """(line, target) of every Markdown link and image outside code blocks and code spans."""
    found = []
    in_block = False
    for number, line in enumerate(page.read_text(encoding="utf-8").splitlines(), 1):
        if FENCE.match(line) or (in_block and line.strip() == "```"):
            in_block = not in_block
            continue
        if in_block:
            continue
        for match in LINK.finditer(re.sub(r"`[^`]*`", "", line)):
            found.append((number, match.group(1)))
    return found


def broken_link(page, target, root):
    """Why a link of a page leads nowhere, or None (web addresses are not followed)."""
    if re.match(r"^[a-z]+:", target):
        return None
    path, _, anchor = target.partition("#")
    destination = (page.parent / path).resolve() if path else page.resolve()
    if not destination.exists():
        return f"{target}: no such file"
    if root.resolve() not in destination.parents and destination != root.resolve():
        return f"{target}: outside the repository"
    if anchor:
        if destination.suffix != ".md":
            return f"{target}: an anchor into a file that is not Markdown"
        if anchor not in anchors(destination):
            return f"{target}: {destination.name} has no heading '#{anchor}'"
    return None


def synopsis_options(text):
    """{command: [options]} of a synopsis block (continuation lines belong to the command above)."""
    options = {}
    command = None
    for line in text.splitlines():
        code = line.split("#", 1)[0]
        start = re.match(r"^\s*svx\s+([a-z-]+)", code)
        if start:
            command = start.group(1)
            options.setdefault(command, [])
        if command:
            options[command] += re.findall(r"(?<![\w-])(--[a-z][a-z0-9-]*)", code)
    return options
