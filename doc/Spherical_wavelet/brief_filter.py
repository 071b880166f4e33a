#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Doxygen INPUT_FILTER: in documentation comments, writes the dot of an
abbreviation ("eq. 12", "Fig. 4", "e.g. ", "i.e. ", "ref. 53") as Doxygen's
".\\ ", so that the automatic brief description does not end there. Code
(outside comments, inside \\code blocks and `backtick` spans) and image
captions are left alone;
line numbers are kept."""
import re
import sys

ABBREV = re.compile(r"(?<![A-Za-z])(eqs?|Eqs?|Figs?|e\.g|i\.e|ref)\. (?=\S)")


def fix(text):
    parts = text.split("`")
    for i in range(0, len(parts), 2):  # outside backtick spans
        parts[i] = ABBREV.sub(lambda m: m.group(1) + ".\\ ", parts[i])
    return "`".join(parts)


def main(path):
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    in_block = path.endswith(".txt")  # the manual's pages are one comment
    in_code = False
    out = []
    for line in lines:
        stripped = line.lstrip()
        doc = in_block or stripped.startswith("///") or stripped.startswith("//!")
        if not path.endswith(".txt"):
            if stripped.startswith("/*!") or stripped.startswith("/**"):
                in_block = "*/" not in stripped
                doc = True
            elif in_block and "*/" in line:
                in_block = False
                doc = True
        if not doc and "///<" in line:  # a member's trailing documentation
            head, tail = line.split("///<", 1)
            line = head + "///<" + fix(tail)
        if doc:
            if re.search(r"\\code\b", line):
                in_code = True
            if not in_code and not re.match(r"\s*(///\s*|\*\s*)?\\image\b", line):
                line = fix(line)  # not in an image's caption, printed verbatim
            if re.search(r"\\endcode\b", line):
                in_code = False
        out.append(line)
    sys.stdout.write("\n".join(out))


if __name__ == "__main__":
    main(sys.argv[1])
