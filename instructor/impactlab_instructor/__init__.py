"""The answer key of the impactlab book's exercises (instructor only).

Not part of the :mod:`impactlab` library. Each exercise of the book (label
``ex-...``) has one function in :mod:`impactlab_instructor.key` that computes its
answers; the solutions of the instructor edition display them with :func:`show`,
the ``{selfcheck}`` boxes of both editions are built from :func:`answers` (only a
salted hash reaches the page, :mod:`impactlab_instructor.selfcheck`), and
``tests/test_exercises.py`` checks each answer against an independent computation.
"""

from .registry import KEY, Answer, answers, glue_answers, show

__all__ = ["KEY", "Answer", "answers", "glue_answers", "show"]
