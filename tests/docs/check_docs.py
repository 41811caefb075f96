"""The docs say what is: every repository path that README.md, a doc
under docs/ or a comment in the sources names exists, and every
`build/rowsim ...` command line in README.md and docs/ names a command and
options that command has (each option looked up in `rowsim <command>
--help`), and every default a doc states for a scenario key is the key's
default in `rowsim keys` (docs/models.md and docs/calibration.md: "`key`
(8)", "(`key`, `name`", "`key`, default V1", and a table row whose first
cell names "(`key`)" with the figure in the second).

    python3 tests/docs/check_docs.py ROOT ROWSIM paths|commands|defaults

Exit 1 with each broken path or option and where it is named.
"""

import pathlib
import re
import shlex
import subprocess
import sys

TOP = r"(?:sim|controller|models|scenarios|tests|render|docs|\.ci)"
# A path: a top-level folder of the repository, then name characters; a
# placeholder (<room>, *, {a,b}, ...) or a path under build/ or out/ is not
# a repository path.
PATH = re.compile(r"(?<![\w./-])(" + TOP + r"/[A-Za-z0-9_./-]*[A-Za-z0-9_])")
SOURCE_SUFFIXES = {".cpp", ".hpp", ".h", ".c", ".py", ".cmake", ".sh", ".yaml", ".txt"}
# Named on purpose as paths that do not exist: a test's missing mesh.
NOT_THERE = {"models/plants/no_such_leaflet.obj"}


def named_paths(root):
    """(path, where) for every path a doc or a source comment names."""
    texts = [root / "README.md", *sorted((root / "docs").rglob("*.md"))]
    sources = [p for p in root.rglob("*") if p.suffix in SOURCE_SUFFIXES or p.name == "CMakeLists.txt"]
    sources = [p for p in sources
               if not any(part.startswith(("build", ".git", "out")) for part in p.relative_to(root).parts)
               and "corpus" not in p.parts and "regressions" not in p.parts]
    for file in texts + sorted(sources):
        for number, line in enumerate(file.read_text(errors="replace").splitlines(), 1):
            for match in PATH.finditer(line):
                path = match.group(1).rstrip(".")
                following = line[match.end():match.end() + 1]
                # a pattern (line_marker_*.yaml, line_marker_{speed}.yaml) or a
                # placeholder in capitals (line_marker_SPEED.yaml) names no one file
                if following in ("*", "{", "<") or re.search(r"[A-Z]{3,}", path):
                    continue
                yield path, "%s:%d" % (file.relative_to(root), number)


def exists(root, path):
    candidate = root / path
    if candidate.exists():
        return True
    # a target's folder named with its file's stem (sim/run/simulation for .hpp/.cpp)
    return any(candidate.with_name(candidate.name + suffix).exists()
               for suffix in (".hpp", ".cpp", ".md", ".py", ".yaml"))


def check_paths(root):
    broken = [(path, where) for path, where in named_paths(root)
              if not exists(root, path) and path not in NOT_THERE]
    for path, where in broken:
        print("%s: names %s, which does not exist" % (where, path))
    return 1 if broken else 0


def command_lines(root):
    for file in [root / "README.md", *sorted((root / "docs").rglob("*.md"))]:
        lines = file.read_text().splitlines()
        for number, line in enumerate(lines, 1):
            text = line.split(" #")[0].strip()
            # a command continued on the next lines
            follow = number
            while text.endswith("\\") and follow < len(lines):
                text = text[:-1] + " " + lines[follow].split(" #")[0].strip()
                follow += 1
            if text.startswith("build/rowsim") and (text == "build/rowsim" or text[12] == " "):
                yield text, "%s:%d" % (file.relative_to(root), number)


def check_commands(root, rowsim):
    helps = {}
    bad = 0
    for text, where in command_lines(root):
        # what the shell substitutes is not rowsim's
        words = shlex.split(re.sub(r"\$\((?:[^()]|\([^()]*\))*\)", "", text))[1:]
        command = words[0] if words and not words[0].startswith("-") else ""
        if command not in helps:
            done = subprocess.run([rowsim, *([command] if command else []), "--help"],
                                  stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            helps[command] = done.stdout if done.returncode == 0 else None
        top = helps.get("")
        if top is None:
            top = helps[""] = subprocess.run([rowsim, "--help"], stdout=subprocess.PIPE,
                                             text=True).stdout
        if command and not re.search(r"^\s+" + re.escape(command) + r"\s", top, flags=re.M):
            helps[command] = None
        if helps[command] is None:
            print("%s: `rowsim %s` is no command: %s" % (where, command, text))
            bad += 1
            continue
        for word in words:
            option = word.split("=")[0]
            if option.startswith("-") and not re.search(r"(?<![\w-])" + re.escape(option) + r"\b",
                                                        helps[command]):
                print("%s: `rowsim %s` has no option %s: %s" % (where, command or "(run)", option,
                                                                  text))
                bad += 1
    return 1 if bad else 0


KEY = r"`((?:sim|field|tractor|implement|sensor|hydraulics|controller|driver|rig|render|models)\.[a-z_0-9]+)`"
NUMBER = r"[-+]?[0-9]*\.?[0-9]+(?:e[-+]?[0-9]+)?"
# What the docs state as a key's default.
STATED = [
    re.compile(KEY + r" \((" + NUMBER + r")\)"),          # `field.groove_fill_mm` (5)
    re.compile(r"\(" + KEY + r", `([^`]+)`"),              # (`tractor.chassis_link`, `chassis`
    re.compile(KEY + r", default ([A-Za-z0-9_.]+)"),        # `field.plant_stage`, default V1
    re.compile(r"^\| [^|]*\(" + KEY + r"\) \| (" + NUMBER + r")"),  # | dead time (`key`) | 0.057 s
]
DEFAULT_DOCS = ["docs/models.md", "docs/calibration.md"]
# A table row whose first cell is only keys and whose second gives their
# values in order: | `a`, `b` | 8 mm, 60 mm | (docs/calibration.md).
KEYS_ROW = re.compile(r"^\| ((?:" + KEY + r"(?:, )?)+) \| ([^|]+) \|")


def stated_defaults(line):
    """(key, stated default) pairs a doc line states."""
    for pattern in STATED:
        for match in pattern.finditer(line):
            yield match.group(1), match.group(2).rstrip(".")
    row = KEYS_ROW.match(line)
    if row:
        keys = re.findall(KEY, row.group(1))
        values = [re.match(NUMBER, v.strip()) for v in row.group(3).split(",")]
        if len(values) == len(keys) and all(values):
            yield from zip(keys, (v.group(0) for v in values))


def key_defaults(rowsim):
    """{key: default as `rowsim keys` prints it}."""
    table = subprocess.run([rowsim, "keys"], stdout=subprocess.PIPE, text=True, check=True).stdout
    defaults = {}
    for line in table.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= 3 and cells[0].startswith("`"):
            defaults[cells[0].strip("`")] = cells[2]
    return defaults


def same(stated, default):
    try:
        return float(stated) == float(default)
    except ValueError:
        return stated == default or default.startswith(stated + ",")


def check_defaults(root, rowsim):
    defaults = key_defaults(rowsim)
    bad = 0
    for name in DEFAULT_DOCS:
        for number, line in enumerate((root / name).read_text().splitlines(), 1):
            for key, stated in stated_defaults(line):
                if key not in defaults:
                    print("%s:%d: %s is no scenario key" % (name, number, key))
                    bad += 1
                elif not same(stated, defaults[key]):
                    print("%s:%d: says %s's default is %s; rowsim keys: %s" %
                          (name, number, key, stated, defaults[key]))
                    bad += 1
    return 1 if bad else 0


def main():
    root, rowsim, what = pathlib.Path(sys.argv[1]), sys.argv[2], sys.argv[3]
    if what == "paths":
        return check_paths(root)
    if what == "defaults":
        return check_defaults(root, rowsim)
    return check_commands(root, rowsim)


if __name__ == "__main__":
    sys.exit(main())
