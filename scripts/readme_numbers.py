#!/usr/bin/env python3
"""Rewrites every number the README quotes from the study in place.

Each quoted number in README.md is followed by the JSON pointer of its value in results.json,
as in `0.0019<!-- /verdict/0/fuzzy_ratio -->`; ReadmeNumbers.* (tests/cli/test_readme_numbers.cpp)
checks them against a fresh default run. After a change that moves the study's results, run

    build/fuzzysmc benchmark --out out/study && scripts/readme_numbers.py out/study/results.json

and read the README's paragraph again: the numbers change, the words around them may have to.
"""
import json
import re
import sys


def value_at(results, pointer):
    value = results
    for key in pointer.strip("/").split("/"):
        value = value[int(key)] if isinstance(value, list) else value[key]
    return value


def printed(value, literal):
    """The value with as many significant digits as the literal it replaces (at least 3)."""
    digits = max(3, len(re.sub(r"[^0-9]", "", literal.split("e")[0]).lstrip("0")))
    text = f"{value:.{digits}g}"
    return text.replace("e+0", "e").replace("e+", "e").replace("e-0", "e-")


def main():
    results = json.load(open(sys.argv[1] if len(sys.argv) > 1 else "out/study/results.json"))
    with open("README.md") as f:
        readme = f.read()
    quoted = re.compile(r"([-+]?[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)(\s*)<!-- (/[^ ]+) -->")
    readme = quoted.sub(lambda m: printed(value_at(results, m.group(3)), m.group(1)) + m.group(2) + "<!-- " + m.group(3) + " -->", readme)
    with open("README.md", "w") as f:
        f.write(readme)


if __name__ == "__main__":
    main()
