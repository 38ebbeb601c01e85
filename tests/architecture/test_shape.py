#!/usr/bin/python3
"""The code's shape, measured (docs/architecture.md, "The shape of the code"):

- no function in src/, apps/ or python/ is longer than MAX_FUNCTION body lines, no file longer than MAX_FILE
  lines;
- a contact law is one unit: every law file of src/laws/ is in the one list (laws::All in
  src/laws/list.hpp), in the order of laws::Kind, and nothing outside src/laws/ names a law's kind
  (nor switches on one): every dispatch goes through the list;
- scratch is owned by its stage: the step's cache holds one member per stage, each a stage's own
  type, and no buffer anywhere is a generic temporary shared between stages;
- input, output and checkpoints live in rooms of their own: src/io/ holds only what every writer
  shares (no YAML, no Spec, no State), and the scenario reader, the writers, the checkpoints and
  the run driver each have a folder.

    test_shape.py SOURCE_DIR
"""
import os
import re
import sys

MAX_FUNCTION = 100
MAX_FILE = 600

root = sys.argv[1]
problems = []


def sources(*folders):
    for folder in folders:
        for base, _, names in os.walk(os.path.join(root, folder)):
            for name in sorted(names):
                if name.endswith((".cpp", ".hpp")):
                    yield os.path.join(base, name)


def rel(path):
    return os.path.relpath(path, root)


def read(*parts):
    """A file's text, or "" and a problem where it is missing."""
    path = os.path.join(root, *parts)
    if not os.path.isfile(path):
        problems.append(f"{os.path.join(*parts)} is missing")
        return ""
    return open(path).read()


def code_of(text):
    """The text with comments, string and character literals blanked (line breaks kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i)
            j = end + len(m.group(1)) + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == "'" and i > 0 and text[i - 1].isalnum() and i + 1 < n and text[i + 1].isalnum():
            out.append(c)  # a digit separator (1'000'000)
            i += 1
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (j - i - 1) + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def without_templates(header):
    """The header without its template parameter lists (template <class L, bool Rot = false>)."""
    out = header
    while True:
        m = re.search(r"\btemplate\s*<", out)
        if not m:
            return out
        depth, j = 1, m.end()
        while j < len(out) and depth:
            depth += {"<": 1, ">": -1}.get(out[j], 0)
            j += 1
        out = out[:m.start()] + out[j:]


def functions(text):
    """(name, first line, body lines) of every function defined at namespace or class scope."""
    code = code_of(text)
    found = []
    stack = []  # (kind, line of the header's start) per open brace
    header_start = 0  # where the text before the next brace began
    paren = 0
    line = 1
    for i, c in enumerate(code):
        if c == "\n":
            line += 1
        elif c == "(":
            paren += 1
        elif c == ")":
            paren -= 1
        elif c in ";" and paren == 0:
            header_start = i + 1
        elif c == "{":
            header = code[header_start:i]
            bare = without_templates(header)
            outer = stack[-1][0] if stack else "namespace"
            if paren > 0 or outer in ("function", "block"):
                kind = "block"
            elif re.search(r"\b(namespace|extern)\b", header) and "(" not in header:
                kind = "namespace"
            elif re.search(r"\b(struct|class|union|enum)\b[^()]*$", header):
                kind = "class"
            elif re.search(r"\)\s*(const|noexcept|override|final|->[^{]*|:[^{]*|\s)*$", bare) and "=" not in \
                    bare.split("(")[0]:
                kind = "function"
            else:
                kind = "block"
            first = code.count("\n", 0, header_start + len(header) - len(header.lstrip())) + 1
            stack.append((kind, first, line, header))
            header_start = i + 1
        elif c == "}":
            if not stack:
                continue
            kind, first, open_line, header = stack.pop()
            if kind == "function":
                name = re.findall(r"([~\w:<>]+)\s*\(", header.split(")")[0] + ")")
                found.append((name[0] if name else "?", first, line - open_line - 1))
            header_start = i + 1
    return found


def forbid(paths, pattern, why):
    """A problem for each match of `pattern` in the code (comments and strings aside) of `paths`."""
    for path in paths:
        code = code_of(open(path).read())
        for m in re.finditer(pattern, code):
            problems.append(f"{rel(path)}:{code.count(chr(10), 0, m.start()) + 1}: '{m.group(0)}': {why}")


# function and file lengths
for path in sources("src", "apps", "python"):
    text = open(path).read()
    lines = text.count("\n")
    if lines > MAX_FILE:
        problems.append(f"{rel(path)} has {lines} lines (at most {MAX_FILE}: split it by concern)")
    for name, first, body in functions(text):
        if body > MAX_FUNCTION:
            problems.append(f"{rel(path)}:{first}: {name} has {body} lines (at most {MAX_FUNCTION}: split it into "
                            "its stages)")

# one law, one place
list_hpp = read("src", "laws", "list.hpp")
listed = re.search(r"using All = List<([^>]*)>;", list_hpp)
listed = [t.strip() for t in listed.group(1).split(",")] if listed else []
enum = re.search(r"enum class Kind[^{]*\{([^}]*)\}", code_of(read("include", "fracdem", "laws.hpp")))
kinds = [k.strip() for k in enum.group(1).split(",") if k.strip()] if enum else []
if listed != kinds:
    problems.append(f"laws::All lists {listed}, laws::Kind names {kinds}: the same laws in the same order")
defined = {}
for path in sources("src/laws"):
    for law in re.findall(r"struct (\w+) \{[^}]*?static constexpr Kind kKind", code_of(open(path).read()), re.S):
        defined[law] = rel(path)
for law in listed:
    if law not in defined:
        problems.append(f"laws::All lists {law}, which no file of src/laws/ defines")
for law, path in defined.items():
    if law not in listed:
        problems.append(f"{path} defines the law {law}, which laws::All does not list")
    if not re.search(rf"#include \"laws/{os.path.basename(path)}\"", list_hpp):
        problems.append(f"src/laws/list.hpp does not include {path}")
names = "|".join(kinds) or "Fractional"
outside = [p for p in sources("src", "apps", "include")
           if not rel(p).startswith(os.path.join("src", "laws")) and rel(p) != os.path.join("include", "fracdem", "laws.hpp")]
# (a switch on a law's kind has such labels)
forbid(outside, rf"\bKind::({names})\b", "a law's kind is dispatched through laws::All (src/laws/list.hpp), not named "
       "outside src/laws/")

# scratch owned by its stage
cache = code_of(read("src", "simulation", "cache.hpp"))
members = re.search(r"struct Cache \{([^}]*)\}", cache)
if cache and not members:
    problems.append("src/simulation/cache.hpp: no struct Cache")
for decl in (members.group(1).split(";") if members else []):
    decl = decl.strip()
    if decl and not re.match(r"\w+::(\w+Scratch|Scratch|Workspace) \w+$", decl):
        problems.append(f"src/simulation/cache.hpp: Cache member '{decl}' is not a stage's own scratch")
forbid(sources("src"), r"\b(tmp|temp|scratch)_\w+", "a buffer is named for what it holds in its stage")

# input, output, checkpoints and the run driver in rooms of their own
for folder in ("scenario", "output", "checkpoint", "run"):
    if not os.path.isdir(os.path.join(root, "src", folder)):
        problems.append(f"src/{folder}/ is missing")
forbid(sources("src/io"), r"yaml|\bSpec\b|\bState\b|\bModel\b", "src/io/ holds the file primitives only")

for p in problems:
    print("FAIL:", p)
if problems:
    sys.exit(1)
print(f"functions within {MAX_FUNCTION} lines and files within {MAX_FILE}; {len(listed)} laws from one list; "
      "each stage's own scratch; input, output, checkpoints and the run driver apart")
