"""The docs say what is: every repository path that README.md, a doc
under docs/ or a comment in the sources names exists, and every
`build/rowsim ...` command line in README.md and docs/ names a command and
options that command has (each option looked up in `rowsim <command>
--help`).

    python3 tests/docs/check_docs.py ROOT ROWSIM paths|commands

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


def main():
    root, rowsim, what = pathlib.Path(sys.argv[1]), sys.argv[2], sys.argv[3]
    return check_paths(root) if what == "paths" else check_commands(root, rowsim)


if __name__ == "__main__":
    sys.exit(main())
