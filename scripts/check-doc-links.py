#!/usr/bin/env python3
"""Checks the relative links of the repository's Markdown files.

Every `[text](target)` and `![alt](target)` outside code fences must name a file that
exists, and a `#fragment` must name a heading of the target (GitHub's anchors: lower case,
punctuation dropped, spaces as hyphens, `-1`, `-2`, ... for repeated headings). Links with a
scheme (https:, mailto:) are not checked. Prints one line per broken link, exit code 1 if
there is one, 2 on bad usage.

    scripts/check-doc-links.py [ROOT]      # default: the repository
    scripts/check-doc-links.py --self-test # the checker on a small tree with broken links
"""
import os
import re
import sys
import tempfile

SKIPPED_DIRS = {".git", "build", "node_modules", "results"}  # results: generated reports
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
HEADING = re.compile(r"^(#{1,6})\s+(.*?)\s*#*\s*$")


def without_code(text):
    """The text with fenced code blocks and inline code spans blanked out."""
    text = re.sub(r"^```.*?^```", "", text, flags=re.S | re.M)
    return re.sub(r"`[^`\n]*`", "", text)


def slug(heading):
    heading = re.sub(r"[^\w\- ]", "", heading.strip().lower())
    return heading.replace(" ", "-")


def anchors(path, cache={}):
    if path not in cache:
        found, seen = set(), {}
        with open(path, encoding="utf-8") as f:
            text = re.sub(r"^```.*?^```", "", f.read(), flags=re.S | re.M)
        for line in text.splitlines():
            m = HEADING.match(line)
            if m:
                s = slug(m.group(2))
                n = seen.get(s, 0)
                seen[s] = n + 1
                found.add(s if n == 0 else f"{s}-{n}")
        cache[path] = found
    return cache[path]


def markdown_files(root):
    for directory, dirs, files in os.walk(root):
        dirs[:] = sorted(d for d in dirs if d not in SKIPPED_DIRS and not d.startswith("build"))
        for name in sorted(files):
            if name.endswith(".md"):
                yield os.path.join(directory, name)


def broken_links(root):
    problems = []
    for md in markdown_files(root):
        with open(md, encoding="utf-8") as f:
            text = without_code(f.read())
        for m in LINK.finditer(text):
            link = m.group(1)
            if re.match(r"^[a-zA-Z][a-zA-Z0-9+.-]*:", link):
                continue  # https:, mailto:, ...
            path, _, fragment = link.partition("#")
            target = os.path.normpath(os.path.join(os.path.dirname(md), path)) if path else md
            where = os.path.relpath(md, root)
            if not os.path.exists(target):
                problems.append(f"{where}: link to a missing file: {link}")
            elif fragment and target.endswith(".md") and fragment not in anchors(target):
                problems.append(f"{where}: no heading for the anchor: {link}")
    return problems


def self_test():
    with tempfile.TemporaryDirectory() as tmp:
        os.makedirs(os.path.join(tmp, "docs"))
        with open(os.path.join(tmp, "docs", "a.md"), "w", encoding="utf-8") as f:
            f.write("# Title\n\n## RT-RRT\\*'s pass (24 December)\n\n## Title\n\n"
                    "[ok](b.md#the-end) [ok](#rt-rrts-pass-24-december) [ok](#title-1)\n"
                    "[bad](missing.md) [bad](b.md#nowhere) `[not a link](x.md)`\n"
                    "```\n[in a fence](y.md)\n```\n[web](https://example.org/x.md)\n")
        with open(os.path.join(tmp, "docs", "b.md"), "w", encoding="utf-8") as f:
            f.write("## The end\n")
        problems = broken_links(tmp)
    expected = ["docs/a.md: link to a missing file: missing.md",
                "docs/a.md: no heading for the anchor: b.md#nowhere"]
    if problems != expected:
        print("self-test failed: got", problems, "expected", expected)
        return 1
    print("self-test passed")
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) > 2 or (len(argv) == 2 and not os.path.isdir(argv[1])):
        print(f"usage: {argv[0]} [ROOT | --self-test] (ROOT must be a directory)", file=sys.stderr)
        return 2
    root = argv[1] if len(argv) == 2 else os.path.join(os.path.dirname(__file__), "..")
    problems = broken_links(os.path.abspath(root))
    for p in problems:
        print(p)
    print(f"check-doc-links: {len(problems)} broken link(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
