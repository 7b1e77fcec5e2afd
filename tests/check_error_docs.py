#!/usr/bin/python3
"""Every error and warning message of USER-PLANTCELL is documented, and every documented one exists.

Usage: check_error_docs.py SOURCE_DIR DOC_PAGE        (exit 0: in step, 1: not, 2: cannot check)
       check_error_docs.py --list SOURCE_DIR          (print the extracted messages)

The source side: every call of error->all / one / warning (and the universe_* variants) and of
the package's wrapper PlantCellCompat::error_one in SOURCE_DIR/*.cpp and *.h, comments removed;
the message argument is a string literal (adjacent literals concatenated, also across lines) or
fmt::format(literal, ...). A message that is not a literal cannot be checked and fails the test
(its call must be rewritten, or the call listed in WRAPPER_DEFINITIONS if it is a wrapper that
forwards a message whose callers are checked). fmt replacement fields ({}, {:.3g}) compare equal
to any doc placeholder; {{ and }} are braces.

The doc side: every definition-list term of DOC_PAGE that is one inline literal at column 0,
``message``, is a documented message; a placeholder is written <name> (letters, digits, _, -, /,
no spaces), so ``Fix plantcell/fn check = <value> must be >= 0``; the definition (what it means,
what to do) follows on the next line, indented.
"""

import difflib
import os
import re
import sys

CALL = re.compile(r"\berror\s*->\s*(all|one|warning|universe_all|universe_one|universe_warn)\s*\("
                  r"|\berror_one\s*\(")
# wrappers that forward a message variable; their callers' literals are extracted instead
WRAPPER_DEFINITIONS = {("plantcell_compat.h", "error_one(LAMMPS_NS::LAMMPS *lmp,"),
                       ("plantcell_compat.h", "error->one(file, line, message)")}
DOC_ENTRY = re.compile(r"^``(.+)``\s*$")
DOC_PLACEHOLDER = re.compile(r"<[A-Za-z0-9_/-]+>")
# fmt's escaped braces and replacement fields, read left to right
FMT_TOKEN = re.compile(r"\{\{|\}\}|\{[^{}]*\}")


def strip_comments(text):
    """C++ text with comments blanked (newlines kept, so line numbers stay)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            i = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * text.count("\n", i, j))
            i = j
        elif c == '"' or c == "'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(text[i:j + 1])
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def call_arguments(text, start):
    """Top-level arguments (source text) of the call whose '(' is at text[start - 1]."""
    args, depth, i, begin = [], 0, start, start
    while i < len(text):
        c = text[i]
        if c == '"' or c == "'":
            j = i + 1
            while text[j] != c:
                j += 2 if text[j] == "\\" else 1
            i = j
        elif c in "([{":
            depth += 1
        elif c in ")]}":
            if depth == 0:
                args.append(text[begin:i].strip())
                return args
            depth -= 1
        elif c == "," and depth == 0:
            args.append(text[begin:i].strip())
            begin = i + 1
        i += 1
    raise ValueError("unterminated call")


ESCAPES = {"n": "\n", "t": "\t", "\\": "\\", '"': '"', "'": "'"}


def string_literal(expr):
    """The value of adjacent C++ string literals making up all of expr, or None."""
    parts, i = [], 0
    expr = expr.strip()
    if not expr.startswith('"'):
        return None
    while i < len(expr):
        if expr[i].isspace():
            i += 1
            continue
        if expr[i] != '"':
            return None
        j = i + 1
        while expr[j] != '"':
            if expr[j] == "\\":
                parts.append(ESCAPES.get(expr[j + 1], expr[j + 1]))
                j += 2
            else:
                parts.append(expr[j])
                j += 1
        i = j + 1
    return "".join(parts)


def message_format(expr):
    """The format string of a message argument: a literal or fmt::format(literal, ...)."""
    literal = string_literal(expr)
    if literal is not None:
        return literal
    m = re.match(r"(?:fmt\s*::\s*)?format\s*\(", expr)
    if m and expr.endswith(")"):
        args = call_arguments(expr, m.end())
        return string_literal(args[0]) if args else None
    return None


def readable(fmt):
    """The doc form of a source format string: each replacement field as <value>."""
    return FMT_TOKEN.sub(lambda m: {"{{": "{", "}}": "}"}.get(m.group(0), "<value>"), fmt)


def normal_doc(text):
    """The compared form of a doc entry: every placeholder <name> as <>."""
    return DOC_PLACEHOLDER.sub("<>", text)


def normal_source(fmt):
    """The compared form of a format string (a literal <word> in it compares as a placeholder)."""
    return normal_doc(readable(fmt))


def source_messages(source_dir):
    """{normal form: (format, [file:line, ...])}, [unextractable calls]."""
    messages, problems = {}, []
    names = sorted(f for f in os.listdir(source_dir) if f.endswith((".cpp", ".h")))
    if not names:
        raise OSError(f"no .cpp or .h files in {source_dir}")
    for name in names:
        with open(os.path.join(source_dir, name), encoding="utf-8") as f:
            text = strip_comments(f.read())
        for m in CALL.finditer(text):
            line = text.count("\n", 0, m.start()) + 1
            where = f"{name}:{line}"
            args = call_arguments(text, m.end())
            call = " ".join(text[m.start():m.end()].split()) + ", ".join(args) + ")"
            if any(name == w and call.startswith(c) for w, c in WRAPPER_DEFINITIONS):
                continue
            # error->X(FLERR, message, ...); error_one(lmp, FLERR, message)
            position = 2 if m.group(0).startswith("error_one") else 1
            fmt = message_format(args[position]) if len(args) > position else None
            if fmt is None:
                problems.append(f"{where}: the message of {call[:100]} is not a string literal "
                                "or fmt::format(literal, ...)")
                continue
            key = normal_source(fmt)
            if not re.search(r"[A-Za-z]", key.replace("<>", "")):
                problems.append(f"{where}: the message {fmt!r} of {call[:100]} is only "
                                "placeholders: its text is built elsewhere")
                continue
            messages.setdefault(key, (fmt, []))[1].append(where)
    return messages, problems


def doc_messages(doc_page):
    """{normal form: (doc text, line)} of the documented messages, [bad entries: no text, twice]."""
    entries, bare = {}, []
    with open(doc_page, encoding="utf-8") as f:
        lines = f.read().split("\n")
    for number, line in enumerate(lines, 1):
        m = DOC_ENTRY.match(line)
        if m:
            key = normal_doc(m.group(1))
            if key in entries:
                bare.append(f"{number}: ``{m.group(1)}`` is listed already at line "
                            f"{entries[key][1]}")
            entries.setdefault(key, (m.group(1), number))
            # the definition: what it means and what to do, indented on the next line
            if number >= len(lines) or not re.match(r"^\s+\S", lines[number]):
                bare.append(f"{number}: ``{m.group(1)}``")
    return entries, bare


def main(argv):
    if len(argv) == 2 and argv[0] == "--list":
        messages, problems = source_messages(argv[1])
        for key, (fmt, where) in sorted(messages.items(), key=lambda kv: kv[1][1][0]):
            print(f"{', '.join(where)}\n    ``{readable(fmt)}``")
        for p in problems:
            print("UNEXTRACTABLE " + p)
        return 0
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    source_dir, doc_page = argv
    try:
        messages, problems = source_messages(source_dir)
        documented, bare = doc_messages(doc_page)
    except (OSError, ValueError) as e:
        print(f"check_error_docs: {e}", file=sys.stderr)
        return 2
    missing = [(messages[k][1], messages[k][0]) for k in messages if k not in documented]
    stale = [documented[k] for k in documented if k not in messages]
    # paths as from the repository root (SOURCE_DIR is src/USER-PLANTCELL)
    root = os.path.dirname(os.path.dirname(os.path.abspath(source_dir)))
    page = os.path.relpath(os.path.abspath(doc_page), root)
    source = os.path.relpath(os.path.abspath(source_dir), root)
    doc_texts = {text: number for text, number in documented.values()}
    for p in problems:
        print(f"UNCHECKABLE: {source}/{p}")
    for where, fmt in sorted(missing):
        near = difflib.get_close_matches(readable(fmt), list(doc_texts), n=1, cutoff=0.5)
        hint = f" (most similar entry, line {doc_texts[near[0]]}: ``{near[0]}``)" if near else ""
        print(f"MISSING in {page}: the message raised at "
              f"{', '.join(source + '/' + w for w in where)}{hint}; add the entry\n"
              f"``{readable(fmt)}``\n"
              "   <what it means>. <what to do>.\n"
              "(rename the placeholders <value> as you like: <keyword>, <ID>, ...)")
    sources = [readable(messages[k][0]) for k in messages]
    for text, number in sorted(stale, key=lambda e: e[1]):
        near = difflib.get_close_matches(text, sources, n=1, cutoff=0.5)
        hint = f"; the closest message in the source: ``{near[0]}``" if near else ""
        print(f"STALE in {page}:{number}: no source file raises ``{text}``{hint}; remove or "
              "update the entry")
    for entry in bare:
        print(f"BAD ENTRY in {page}:{entry}: each message once, with what it means and what to do "
              "indented below it")
    print(f"{len(messages)} messages in the source, {len(documented)} documented: "
          f"{len(missing)} missing, {len(stale)} stale, {len(problems)} uncheckable, "
          f"{len(bare)} bad entries")
    return 1 if missing or stale or problems or bare else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
