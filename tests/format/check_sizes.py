#!/usr/bin/env python3
"""Files stay small enough to read: no C++ file over 500 lines, no function
over 80 (docs/architecture.md). Braces are matched after comments, strings
and character literals are blanked; a brace opens a function where every
enclosing brace is a namespace or a class."""
import pathlib
import re
import subprocess
import sys

MAX_FILE_LINES = 500
MAX_FUNCTION_LINES = 80


def cpp_files(root):
    try:
        out = subprocess.check_output(["git", "ls-files", "*.cpp", "*.h", "*.inc"], cwd=root, text=True,
                                      stderr=subprocess.DEVNULL)
        return [root / f for f in out.split()]
    except (OSError, subprocess.CalledProcessError):
        return sorted(p for d in ("src", "tests", "bench", "render") for p in (root / d).rglob("*")
                      if p.suffix in (".cpp", ".h", ".inc"))


def long_functions(lines):
    stack = []  # (kind, first line index)
    for i, line in enumerate(lines):
        code = re.sub(r"//.*", "", line)
        code = re.sub(r'"(\\.|[^"\\])*"', '""', code)
        code = re.sub(r"'(\\.|[^'\\])'", "''", code)
        for ch in code:
            if ch == "{":
                if re.search(r"^\s*(inline\s+)?namespace\b", code) or (not stack and re.search(r"\bnamespace\b", code)):
                    kind = "namespace"
                elif re.search(r"\b(struct|class|union)\b", code) and ")" not in code:
                    kind = "class"
                elif all(k in ("namespace", "class") for k, _ in stack):
                    kind = "function"
                else:
                    kind = "block"
                stack.append((kind, i))
            elif ch == "}" and stack:
                kind, first = stack.pop()
                if kind == "function" and i - first + 1 > MAX_FUNCTION_LINES:
                    yield first + 1, i - first + 1


def main():
    root = pathlib.Path(sys.argv[1])
    files = cpp_files(root)
    if not files:
        print(f"check_sizes: no C++ file found under {root}", file=sys.stderr)
        return 1
    problems = []
    for path in files:
        lines = path.read_text().split("\n")
        if len(lines) > MAX_FILE_LINES:
            problems.append(f"{path.relative_to(root)}: {len(lines)} lines, expected at most {MAX_FILE_LINES}")
        for first, length in long_functions(lines):
            problems.append(f"{path.relative_to(root)}:{first}: a function of {length} lines, "
                            f"expected at most {MAX_FUNCTION_LINES}")
    for problem in problems:
        print(problem, file=sys.stderr)
    print(f"check_sizes: {len(files)} files, {len(problems)} too long")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
