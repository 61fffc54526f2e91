"""The exercises of the book, found in its chapters (for tests and export scripts).

Format of an exercise in a chapter ``book/<chapter>.md`` (MyST)::

    ```{exercise-start} <title>
    :label: ex-<chapter>-<name>
    ```
    ```{exercise-meta} ex-<chapter>-<name>
    :kind: compute | derive | explore | critique | bug hunt
    :difficulty: 1 | 2 | 3
    :time: <minutes>
    :objectives: <objective>; <objective>
    ```
    <statement, may hold {explorer}`...` links>
    ```{selfcheck} ex-<chapter>-<name> <answer name>      (0 or more)
    :prompt: ...
    ```
    :::{admonition} Hint 1                                   (1 or more)
    :class: dropdown
    ...
    :::
    ```{exercise-end}
    ```

    ```{solution-start} ex-<chapter>-<name>
    :class: dropdown
    ```
    <solution: code cells call impactlab_instructor>
    ```{solution-end}
    ```

The answer key of ``ex-...`` is :func:`impactlab_instructor.answers` ``("ex-...")``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

EXERCISE = re.compile(
    r"```\{exercise-start\}[ \t]*(?P<title>[^\n]*)\n:label: (?P<label>\S+)\n```\n"
    r"(?P<body>.*?)```\{exercise-end\}\n```", re.S)
META = re.compile(r"```\{exercise-meta\} (?P<label>\S+)\n(?P<opts>(?::[a-z]+:[^\n]*\n)+)```\n")
SELFCHECK = re.compile(r"```\{selfcheck\} (?P<label>\S+) (?P<name>\S+)\n(?::prompt:[^\n]*\n)?```")
HINT = re.compile(r":::\{admonition\} (?P<title>Hint[^\n]*)\n:class: dropdown\n(?P<text>.*?)\n:::",
                  re.S)
EXPLORER = re.compile(r"\{explorer\}`(?P<state>[^`]+)`")


@dataclass
class Exercise:
    label: str
    chapter: str
    title: str
    meta: dict
    statement: str
    hints: list[str] = field(default_factory=list)
    selfchecks: list[str] = field(default_factory=list)
    explorer_links: list[str] = field(default_factory=list)
    solution: str | None = None


def _solution(text: str, label: str) -> str | None:
    m = re.search(r"```\{solution-start\} " + re.escape(label) + r"\n(.*?)```\{solution-end\}",
                  text, re.S)
    return m.group(1) if m else None


def exercises(book: Path | str | None = None) -> list[Exercise]:
    """Every exercise of ``book/*.md`` (default: the repository's ``book/``), in file order."""
    book = Path(book) if book else Path(__file__).resolve().parents[2] / "book"
    out = []
    for path in sorted(book.glob("*.md")):
        text = path.read_text(encoding="utf-8")
        for m in EXERCISE.finditer(text):
            body = m.group("body")
            meta = {}
            mm = META.search(body)
            if mm and mm.group("label") == m.group("label"):
                for line in mm.group("opts").splitlines():
                    key, _, value = line[1:].partition(":")
                    meta[key.strip()] = value.strip()
            statement = META.sub("", body)
            statement = HINT.sub("", SELFCHECK.sub("", statement)).strip()
            out.append(Exercise(
                label=m.group("label"), chapter=path.stem, title=m.group("title").strip(),
                meta=meta, statement=statement,
                hints=[h.group("text").strip() for h in HINT.finditer(body)],
                selfchecks=[s.group("name") for s in SELFCHECK.finditer(body)
                            if s.group("label") == m.group("label")],
                explorer_links=[e.group("state") for e in EXPLORER.finditer(body)],
                solution=_solution(text, m.group("label"))))
    return out
