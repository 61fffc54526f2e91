"""TEMPORARY shim, to be deleted as soon as book/injury_index.md no longer imports it.

The answer key left the library (issue 12): it is the instructor-only package
``impactlab_instructor`` (``instructor/`` in the repository). book/injury_index.md
(helper F's, being edited) still calls ``impactlab.exercises`` in two solutions; this
module forwards them so the chapter keeps building meanwhile.
tests/test_exercises.py fails while this file exists.
"""

from impactlab_instructor.key.injury import lower_acceleration_example, softer_padding

__all__ = ["lower_acceleration_example", "softer_padding"]
