#!/usr/bin/python3
"""Checks on the lecture notes (lectures/NN-*.md), two modes:

  check_notes.py commands --rayster BIN NOTE.md
      Every command shown in the note runs. Convention (lectures/README.md): commands are in
      ```sh fenced blocks, one per line (a trailing backslash continues it), each starting
      with `rayster ` (the program on PATH), with paths relative to the repository's top
      folder and outputs under out/. They run in order, in a temporary folder holding a copy
      of scenes/ and an empty out/, with `rayster` replaced by BIN. Fails naming the note and
      the line for a line that is not a rayster command and for a command that does not exit 0
      (or, with a trailing comment `# exits N`, that does not exit N: e.g. a compare run on a
      deliberate mistake, which exits 1 because the renders disagree).
      It also checks what the note says a command prints, in the same run, in note order:
        <!-- expect: rayster ARGS => TEXT -->
            some line of the command's output contains TEXT (see NUMBERS below);
        <!-- transcript: rayster ARGS -->
            on the line before a plain ``` block: every line of the block (a line "..." is
            skipped) matches a line of the command's output, in order, as TEXT does.
      NUMBERS: the words of TEXT must be in the output line as written (runs of spaces count as
      one); each number of TEXT must equal the output's number at that place to the precision
      the note prints it with (half a unit in its last digit) or to a relative 1e-5 (five
      significant digits), whichever is coarser: a note may round, and a last-bits change of a
      float (another summation order, a vectorized loop) is not an error in a note.

  check_notes.py markers NOTE.md ...
      Every link from a note to a source file (../common/x.cpp, ../raster/y.h, ...) must land
      on a file that carries the note's marker `// lecture NN:` (NN: the note's number); every
      marker the note quotes (`// lecture NN: what`) must be in the file linked on the same
      line; every relative link (files, figures) must exist.
      FAST FILES: a source file whose first line is
        // Must equal REFERENCE[ to rounding] (TEST); speed: docs/performance.md
      is a fast version of REFERENCE. Markers belong in the reference code, so a fast file
      carries none (every such file of the source folders is checked), REFERENCE and TEST must
      exist, and a note may link a fast file only after linking its REFERENCE (earlier in the
      note, or earlier in the same paragraph), in a paragraph that calls it "faster".
"""
from __future__ import annotations

import argparse
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
SOURCE_SUFFIXES = {".h", ".cpp", ".cmake", ".in"}
LINK = re.compile(r"\]\(([^)\s]+)\)")
EXPECT_EXIT = re.compile(r"#\s*exits\s+(\d+)\b")  # `rayster ... # exits 1`: that exit code is expected
MARKER = re.compile(r"//\s*lecture (\d\d): ([^`]+?)\s*`")
FAST_OPENING = re.compile(r"// Must equal (\S+)(?: to rounding)? \((tests/\S+)\); speed: docs/performance\.md$")
ANY_MARKER = re.compile(r"//\s*lecture \d\d:")
SOURCE_FOLDERS = ("app", "common", "compare", "gl", "raster", "raycast")


def sh_commands(note: Path):
    """Yields (line number, command text) of every ```sh block line; raises on a bad line."""
    in_sh, pending, start = False, "", 0
    for number, line in enumerate(note.read_text().splitlines(), 1):
        stripped = line.strip()
        if stripped.startswith("```"):
            in_sh = stripped == "```sh" if not in_sh else False
            continue
        if not in_sh or (not pending and (not stripped or stripped.startswith("#"))):
            continue
        if not pending:
            start = number
        pending += (" " if pending else "") + stripped.removesuffix("\\").strip()
        if stripped.endswith("\\"):
            continue
        yield start, pending
        pending = ""


NUMBER = r"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?|[-+]?inf\b|nan\b"
EXPECT = re.compile(r"<!--\s*expect:\s*(rayster .+?)\s*=>\s*(.+?)\s*-->")
TRANSCRIPT = re.compile(r"<!--\s*transcript:\s*(rayster .+?)\s*-->")


def number_tolerance(written: str) -> float:
    """Half a unit in the last digit written, or a relative 1e-5, whichever is coarser."""
    if written.lstrip("+-") in ("inf", "nan"):
        return 0.0
    mantissa, _, exponent = written.lower().partition("e")
    decimals = len(mantissa.partition(".")[2])
    half_unit = 0.5 * 10.0 ** (-decimals) * 10.0 ** int(exponent or 0)
    return max(half_unit, 1e-5 * abs(float(written)))


def text_pattern(text: str):
    """A regex for TEXT: its words literal (spaces: one or more), its numbers captured."""
    parts, numbers, last = [], [], 0
    for m in re.finditer(NUMBER, text):
        words = text[last:m.start()]
        parts.append(r"\s+".join(re.escape(w) for w in re.split(r"\s+", words)) if words.strip() else
                     (r"\s+" if words else ""))
        parts.append(f"({NUMBER})")
        numbers.append(m.group(0))
        last = m.end()
    tail = text[last:]
    parts.append(r"\s+".join(re.escape(w) for w in re.split(r"\s+", tail)) if tail.strip() else "")
    return re.compile("".join(parts)), numbers


def line_matches(text: str, line: str) -> bool:
    pattern, written = text_pattern(text.strip())
    for m in pattern.finditer(line):
        if all(float(got) == float(want) or abs(float(got) - float(want)) <= number_tolerance(want)
               for got, want in zip(m.groups(), written)):
            return True
    return False


def note_items(note: Path):
    """Yields, in note order, ("sh", line, command), ("expect", line, command, text) and
    ("transcript", line, command, [block lines])."""
    lines = note.read_text().splitlines()
    sh = {start: command for start, command in sh_commands(note)}
    pending_transcript = None
    in_code, block, block_start = False, [], 0
    for number, line in enumerate(lines, 1):
        if number in sh:
            yield ("sh", number, sh[number])
        stripped = line.strip()
        if not in_code:
            for m in EXPECT.finditer(line):
                yield ("expect", number, m.group(1), m.group(2))
            m = TRANSCRIPT.search(line)
            if m:
                pending_transcript = (number, m.group(1))
                continue
        if stripped.startswith("```"):
            if not in_code:
                in_code, block, block_start = True, [], number
                if pending_transcript and stripped != "```":
                    pending_transcript = None  # a transcript is a plain ``` block
            else:
                in_code = False
                if pending_transcript:
                    yield ("transcript", pending_transcript[0], pending_transcript[1], block)
                pending_transcript = None
            continue
        if in_code:
            block.append(line)
        elif stripped and pending_transcript:
            pending_transcript = None  # text between the marker and the block: not a transcript


def run_rayster(rayster: Path, words, work: Path):
    return subprocess.run([str(rayster), *words[1:]], cwd=work, capture_output=True, text=True,
                          timeout=300)


def check_output(kind: str, rel, line: int, command: str, expected, output: str, failures) -> None:
    out_lines = output.splitlines()
    if kind == "expect":
        if not any(line_matches(expected, o) for o in out_lines):
            failures.append(f"{rel}:{line}: `{command}` prints no line matching \"{expected}\"")
        return
    at = 0
    for want in expected:
        if not want.strip() or want.strip() == "...":
            continue
        found = next((i for i in range(at, len(out_lines)) if line_matches(want, out_lines[i])), None)
        if found is None:
            failures.append(f"{rel}:{line}: transcript of `{command}`: no output line (in order) "
                            f"matches \"{want.strip()}\"")
            return
        at = found + 1


def check_commands(note: Path, rayster: Path) -> int:
    failures, count, checked = [], 0, 0
    rel = note.relative_to(REPO) if note.is_relative_to(REPO) else note
    with tempfile.TemporaryDirectory(prefix="rayster-note-") as tmp:
        work = Path(tmp)
        shutil.copytree(REPO / "scenes", work / "scenes")
        (work / "out").mkdir()
        for item in note_items(note):
            kind, line, command = item[0], item[1], item[2]
            words = shlex.split(command, comments=True)
            if not words:
                continue
            if kind != "sh":
                checked += 1
                done = run_rayster(rayster, words, work)
                if done.returncode != 0:
                    failures.append(f"{rel}:{line}: `{command}` exited {done.returncode}: "
                                    f"{done.stderr.strip()}")
                    continue
                before = len(failures)
                check_output(kind, rel, line, command, item[3], done.stdout, failures)
                print(f"{'ok' if len(failures) == before else 'FAIL':7} {rel}:{line}: {kind} {command}")
                continue
            if words[0] != "rayster":
                failures.append(f"{rel}:{line}: not a rayster command (the convention: each line of a "
                                f"```sh block starts with `rayster `): {command}")
                continue
            count += 1
            expect = EXPECT_EXIT.search(command)
            expected = int(expect.group(1)) if expect else 0
            try:
                done = run_rayster(rayster, words, work)
            except subprocess.TimeoutExpired:
                failures.append(f"{rel}:{line}: `{command}` took more than 300 s")
                continue
            status = "ok" if done.returncode == expected else f"exit {done.returncode}"
            print(f"{status:7} {rel}:{line}: {command}")
            if done.returncode != expected:
                failures.append(f"{rel}:{line}: `{command}` exited {done.returncode}, expected {expected}: "
                                f"{done.stderr.strip()}")
    if count == 0 and not failures:
        failures.append(f"{rel}: no ```sh commands found (every note shows at least one)")
    for f in failures:
        print("FAIL:", f, file=sys.stderr)
    print(f"{count} commands of {rel} run, {checked} printed outputs checked, {len(failures)} failures")
    return 1 if failures else 0


def blocks(note: Path):
    """Yields (first line number, text) of each paragraph, list item, table row or heading
    outside fenced code: the unit a link and the markers it names are looked up in."""
    in_code, lines, first = False, [], 0
    for number, line in enumerate(note.read_text().splitlines(), 1):
        stripped = line.strip()
        if stripped.startswith("```"):
            in_code = not in_code
            if lines:
                yield first, " ".join(lines)
            lines = []
            continue
        if in_code:
            continue
        starts_block = (not stripped or stripped.startswith(("- ", "|", "#", ">"))
                        or re.match(r"\d+\. ", stripped))
        if starts_block and lines:
            yield first, " ".join(lines)
            lines = []
        if stripped:
            if not lines:
                first = number
            lines.append(stripped)
    if lines:
        yield first, " ".join(lines)


def fast_reference(source: Path):
    """For a fast file (its first line FAST_OPENING): (reference, test) as repository paths;
    else None."""
    lines = source.read_text().splitlines()
    m = FAST_OPENING.match(lines[0]) if lines else None
    return (REPO / m.group(1), REPO / m.group(2)) if m else None


def check_fast_files(failures) -> int:
    """Every fast file of the source folders: no lecture marker, its reference and test exist."""
    count = 0
    for folder in SOURCE_FOLDERS:
        for source in sorted((REPO / folder).glob("*")):
            if source.suffix not in (".h", ".cpp"):
                continue
            fast = fast_reference(source)
            if not fast:
                first = source.read_text().partition("\n")[0]
                if first.startswith("// Must equal"):
                    failures.append(f"{source.relative_to(REPO)}:1: not the fast file's opening line "
                                    f"(// Must equal REFERENCE (TEST); speed: docs/performance.md): {first}")
                continue
            count += 1
            rel = source.relative_to(REPO)
            for path in fast:
                if not path.is_file():
                    failures.append(f"{rel}:1: names {path.relative_to(REPO)}, which does not exist")
            for number, line in enumerate(source.read_text().splitlines(), 1):
                if ANY_MARKER.search(line):
                    failures.append(f"{rel}:{number}: a fast file carries a lecture marker (it belongs "
                                    f"in {fast[0].relative_to(REPO)}): {line.strip()}")
    return count


def check_markers(notes: list[Path]) -> int:
    failures, checked, quoted = [], 0, 0
    fast_files = check_fast_files(failures)
    for note in notes:
        rel = note.relative_to(REPO) if note.is_relative_to(REPO) else note
        m = re.match(r"(\d\d)-", note.name)
        number = m.group(1) if m else None
        linked: list[Path] = []  # the note's links so far, in order
        for line_no, text in blocks(note):
            sources = []
            for link in LINK.findall(text):
                if re.match(r"[a-z]+:", link) or link.startswith("#"):
                    continue  # a URL or an anchor in the same page
                target = (note.parent / link.split("#")[0]).resolve()
                if not target.exists():
                    failures.append(f"{rel}:{line_no}: broken link {link}")
                    continue
                fast = fast_reference(target) if target.suffix in (".h", ".cpp") else None
                if number and fast:
                    # The one-sentence mention of the fast path: after the reference, no marker.
                    checked += 1
                    if fast[0] not in linked:
                        failures.append(f"{rel}:{line_no}: links the fast {link} before its reference "
                                        f"{fast[0].relative_to(REPO)}")
                    if "faster" not in text:
                        failures.append(f"{rel}:{line_no}: links the fast {link} without saying it is "
                                        f"the faster version of {fast[0].relative_to(REPO)}")
                elif number and target.suffix in SOURCE_SUFFIXES:
                    checked += 1
                    sources.append(target)
                    if f"// lecture {number}:" not in target.read_text():
                        failures.append(f"{rel}:{line_no}: {link} has no `// lecture {number}:` marker")
                linked.append(target)
            if not number:
                continue  # README.md: links only
            for marker_no, what in MARKER.findall(text):
                quoted += 1
                marker = f"// lecture {marker_no}: {what}"
                if not sources:
                    failures.append(f"{rel}:{line_no}: marker `{marker}` quoted without a link to its file "
                                    f"in the same paragraph, list item or table row")
                elif not any(marker in t.read_text() for t in sources):
                    failures.append(f"{rel}:{line_no}: marker `{marker}` is in none of "
                                    f"{', '.join(str(t.relative_to(REPO)) for t in sources)}")
    for f in failures:
        print("FAIL:", f, file=sys.stderr)
    print(f"{len(notes)} notes, {checked} links to source files, {quoted} quoted markers and "
          f"{fast_files} fast files checked, {len(failures)} failures")
    return 1 if failures else 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="mode", required=True)
    c = sub.add_parser("commands")
    c.add_argument("--rayster", required=True, type=Path)
    c.add_argument("note", type=Path)
    m = sub.add_parser("markers")
    m.add_argument("notes", type=Path, nargs="*")
    args = parser.parse_args()
    if args.mode == "commands":
        if not args.rayster.is_file():
            print(f"FAIL: {args.rayster}: no such program", file=sys.stderr)
            return 1
        return check_commands(args.note.resolve(), args.rayster.resolve())
    return check_markers([n.resolve() for n in args.notes])


if __name__ == "__main__":
    sys.exit(main())
