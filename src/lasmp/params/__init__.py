"""Parameter sets with SI units, defaults from the thesis's tables, and validation.

``lasmp.params.checks`` holds the small validators every solver uses so that bad
input always fails the same way: a ``ValueError`` that names the parameter, its
value and what is allowed.
"""

from lasmp.params.checks import check_choice, check_range, suggest

__all__ = ["check_choice", "check_range", "suggest"]
