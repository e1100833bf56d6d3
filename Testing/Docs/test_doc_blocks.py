"""Runs every command and script of the README and docs/, and follows every link (issue 30).

Each page's blocks run in order in a folder of their own, which holds small volumes and stores
of the embedded defaults under the names the pages use (head.mhd, labels.mhd, head.svx,
labels.svx) and links to the repository's Examples/, Benchmarks/, docs/ and the build as build/,
so that a page reads as if run from the clone's root after `. build/env.sh`. How a block is
treated: doc_blocks.py. SVX_BUILD_DIR is the build; run under an X server (blocks draw).
With --count, prints how many blocks each page has of each kind instead.
"""

import os
import pathlib
import re
import shutil
import subprocess
import sys

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import doc_blocks  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
PAGES = [ROOT / "README.md"] + sorted((ROOT / "docs").rglob("*.md"))
LINKED = ["Examples", "Benchmarks", "Testing", "docs", "Python"]
FIXTURES = {
    "head.mhd": ["generate", "phantom", "head.mhd", "--size", "128"],
    "labels.mhd": ["generate", "shapes", "labels.mhd", "--size", "128"],
    "head.svx": ["convert", "head.mhd", "head.svx", "--kind", "intensity", "--baselines"],
    "labels.svx": ["convert", "labels.mhd", "labels.svx", "--kind", "labels", "--baselines"],
}
BLOCK_TIMEOUT = 600
X_RETRIES = 5  # Debian's pvbatch on Xvfb fails now and then with this message only
X_FAILURE = "bad X server connection"


def page_id(page):
    return str(page.relative_to(ROOT))


def build_dir():
    build = os.environ.get("SVX_BUILD_DIR")
    if not build or not (pathlib.Path(build) / "env.sh").is_file():
        pytest.fail("SVX_BUILD_DIR must name a build folder (with env.sh)")
    return pathlib.Path(build)


@pytest.fixture(scope="session")
def environment():
    """The environment `. build/env.sh` makes."""
    out = subprocess.run(["bash", "-c", f'. "{build_dir()}/env.sh" && env -0'], check=True,
                         capture_output=True).stdout
    environment = dict(item.split("=", 1) for item in out.decode().split("\0") if "=" in item)
    # The pages say python3 for Debian's /usr/bin/python3, which sees ParaView's VTK.
    environment["PATH"] = f"{build_dir()}/bin:/usr/bin:{environment['PATH']}"
    return environment


@pytest.fixture(scope="session")
def fixtures(tmp_path_factory, environment):
    folder = tmp_path_factory.mktemp("fixtures")
    for name, arguments in FIXTURES.items():
        subprocess.run(["svx"] + arguments, cwd=folder, env=environment, check=True,
                       capture_output=True)
        assert (folder / name).exists()
    return folder


def page_folder(tmp_path, fixtures):
    for item in fixtures.iterdir():
        shutil.copy(item, tmp_path / item.name)
    for name in LINKED:
        (tmp_path / name).symlink_to(ROOT / name)
    (tmp_path / "build").symlink_to(build_dir())
    return tmp_path


def run(command, folder, environment, block):
    for attempt in range(X_RETRIES):
        try:
            done = subprocess.run(command, cwd=folder, env=environment, text=True,
                                  capture_output=True, timeout=BLOCK_TIMEOUT)
        except subprocess.TimeoutExpired:
            pytest.fail(f"{block.where()}: still running after {BLOCK_TIMEOUT} s:\n{block.text}")
        if done.returncode == 0 or X_FAILURE not in done.stdout + done.stderr:
            break
    if done.returncode != 0:
        pytest.fail(f"{block.where()}: exit code {done.returncode}\n--- block\n{block.text}"
                    f"--- stdout\n{done.stdout[-4000:]}\n--- stderr\n{done.stderr[-4000:]}")
    for line in (done.stdout + done.stderr).splitlines():
        # VTK reports errors on stderr and goes on; a documented example must not make one.
        if line.startswith("ERROR:") or "Traceback" in line:
            pytest.fail(f"{block.where()}: printed an error\n--- block\n{block.text}"
                        f"--- output\n{done.stdout[-4000:]}\n{done.stderr[-4000:]}")


def pictures(folder):
    return {p: p.stat().st_mtime_ns for p in folder.rglob("*.png") if not p.is_symlink()
            and not any(part in LINKED + ["build"] for part in p.relative_to(folder).parts)}


def check_pictures_show_something(before, folder, block):
    """A picture a block wrote shows something: over 1 % of it differs from its corner."""
    from PIL import Image
    import numpy
    for path, stamp in pictures(folder).items():
        if before.get(path) == stamp:
            continue
        image = Image.open(path)
        pixels = numpy.asarray(image).astype(float)
        pixels = pixels.reshape(pixels.shape[0], pixels.shape[1], -1)[:, :, :3]
        # 16-bit id maps hold label values + 1: any difference counts there.
        threshold = 0 if image.mode.startswith("I") else 10
        differs = numpy.abs(pixels - pixels[0, 0]).sum(axis=2) > threshold
        assert differs.mean() > 0.01, f"{block.where()}: {path.name} shows nothing"


def all_blocks():
    return [block for page in PAGES for block in doc_blocks.blocks(page)]


def test_every_block_is_run_marked_or_output():
    problems = [p for p in map(doc_blocks.problem, all_blocks()) if p]
    assert not problems, "\n".join(problems)


def test_no_link_is_broken():
    broken = []
    for page in PAGES:
        for line, target in doc_blocks.links(page):
            why = doc_blocks.broken_link(page, target, ROOT)
            if why:
                broken.append(f"{page_id(page)}:{line}: {why}")
    assert not broken, "\n".join(broken)


def test_every_page_is_linked_from_the_readme_or_a_page():
    linked = set()
    for page in PAGES:
        for _, target in doc_blocks.links(page):
            path = target.partition("#")[0]
            if path and not re.match(r"^[a-z]+:", path):
                linked.add((page.parent / path).resolve())
    orphans = [page_id(p) for p in PAGES[1:] if p.resolve() not in linked]
    assert not orphans, "pages no other page links to: " + ", ".join(orphans)


def test_readme_is_an_entry_point():
    lines = (ROOT / "README.md").read_text(encoding="utf-8").splitlines()
    assert len(lines) <= 300, f"README.md has {len(lines)} lines, more than 300"
    top = "\n".join(lines[:40])
    assert "./setup.sh demo" in top and "./setup.sh test" in top, \
        "the two set-up commands must be near the README's top"


def test_excerpts_are_in_their_files():
    for block in all_blocks():
        if block.marker != "excerpt":
            continue
        source = (ROOT / block.value)
        assert source.is_file(), f"{block.where()}: no file {block.value}"
        remaining = [line.strip() for line in source.read_text(encoding="utf-8").splitlines()]
        for line in filter(None, (line.strip() for line in block.text.splitlines())):
            assert line in remaining, f"{block.where()}: '{line}' is not in {block.value} (in order)"
            remaining = remaining[remaining.index(line) + 1:]


HELP_OPTION = re.compile(r"^\s+(?:-\w,)?(--[a-z][a-z0-9-]*)", re.M)
COMMAND = re.compile(r"^  ([a-z-]+(?:, [a-z-]+)*)\s{2,}\S", re.M)


def svx_help(environment, *command):
    done = subprocess.run(["svx", *command, "--help"], env=environment, text=True,
                          capture_output=True)
    assert done.returncode == 0, f"svx {' '.join(command)} --help failed"
    return done.stdout


def test_synopses_match_svx_help_both_ways(environment):
    """Every option a synopsis names exists, and every option and command svx has is named."""
    synopses = [b for b in all_blocks() if b.marker == "synopsis"]
    assert synopses, "no synopsis of svx in the documentation"
    named = {}
    for block in synopses:
        options = doc_blocks.synopsis_options(block.text)
        assert options, f"{block.where()}: a synopsis that names no svx command"
        for command, names in options.items():
            help_options = set(HELP_OPTION.findall(svx_help(environment, command)))
            unknown = sorted(set(names) - help_options)
            assert not unknown, f"{block.where()}: svx {command} has no {', '.join(unknown)}"
            named.setdefault(command, set()).update(names)
    listing = svx_help(environment).split("Subcommands:", 1)[1]
    commands = [c for line in COMMAND.findall(listing) for c in line.split(", ")]
    assert commands, "svx --help lists no commands"
    for command in commands:
        assert command in named, f"no synopsis names svx {command}"
        help_options = set(HELP_OPTION.findall(svx_help(environment, command)))
        missing = sorted(help_options - named[command] - {"--help", "--help-all"})
        assert not missing, f"the synopsis of svx {command} lacks {', '.join(missing)}"


RUN_PAGES = [p for p in PAGES if any(b.language in doc_blocks.RUNNABLE and b.marker != "not run"
                                     for b in doc_blocks.blocks(p))]


@pytest.mark.parametrize("page", RUN_PAGES, ids=page_id)
def test_page_blocks_run(page, tmp_path, fixtures, environment):
    folder = page_folder(tmp_path, fixtures)
    python_so_far = ""
    ran = 0
    for number, block in enumerate(doc_blocks.blocks(page)):
        if block.marker == "file":
            (folder / block.value).write_text(block.text)
            continue
        if block.language not in doc_blocks.RUNNABLE or block.marker in ("not run", "synopsis"):
            continue
        if block.marker == "needs data" and not pathlib.Path(environment.get("SVX_DATA_DIR", "")).is_dir():
            continue  # ../shared/data is absent: skipped, as the tests on real data are
        before = pictures(folder)
        if block.language == "sh":
            run(["bash", "-euo", "pipefail", "-c", block.text], folder, environment, block)
        else:
            script = (python_so_far if block.marker == "continues" else "") + block.text
            python_so_far = script
            path = folder / f"block_{number}.py"
            path.write_text(script)
            interpreter = ["pvbatch"] if block.value == "pvbatch" else ["/usr/bin/python3"]
            run(interpreter + [str(path)], folder, environment, block)
        check_pictures_show_something(before, folder, block)
        ran += 1
    assert ran > 0


def count():
    kinds = {}
    for page in PAGES:
        for block in doc_blocks.blocks(page):
            if block.marker in ("not run", "file", "excerpt", "synopsis"):
                kind = block.marker
            elif block.language in doc_blocks.RUNNABLE:
                kind = "run"
            else:
                kind = block.language or "unmarked"
            kinds.setdefault(page_id(page), {}).setdefault(kind, 0)
            kinds[page_id(page)][kind] += 1
    total = {}
    for page, by_kind in kinds.items():
        print(page, ", ".join(f"{n} {k}" for k, n in sorted(by_kind.items())))
        for k, n in by_kind.items():
            total[k] = total.get(k, 0) + n
    print("all pages:", ", ".join(f"{n} {k}" for k, n in sorted(total.items())))


if __name__ == "__main__" and "--count" in sys.argv:
    count()
