"""Sections of a generated Markdown report that other scripts (or people) write: each between
`<!-- begin NAME -->` and `<!-- end NAME -->`, kept when the report is generated again.
docs/benchmarks/rendering.md holds the quality evaluation (render_benchmark.py), the speed
tables (render_speed.py) and the profile of a frame (written by hand).
"""

import os
import re


def _pattern(name):
    return re.compile(r"<!-- begin %s -->\n(.*?)<!-- end %s -->\n" % (re.escape(name), re.escape(name)), re.S)


def read_section(path, name):
    """The section's text, or None where the report or the section is absent."""
    if not os.path.exists(path):
        return None
    match = _pattern(name).search(open(path).read())
    return match.group(1) if match else None


def section(name, text):
    """The section as it stands in a report."""
    return "<!-- begin %s -->\n%s<!-- end %s -->\n" % (name, text if text.endswith("\n") else text + "\n", name)


def write_section(path, name, text):
    """Replaces the section in the report (appending it where it is absent)."""
    report = open(path).read() if os.path.exists(path) else ""
    block = section(name, text)
    if _pattern(name).search(report):
        report = _pattern(name).sub(lambda _: block, report, count=1)
    else:
        report = report + ("\n" if report and not report.endswith("\n\n") else "") + block
    with open(path, "w") as f:
        f.write(report)
