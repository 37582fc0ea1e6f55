"""Small helpers for messages a user reads."""

from __future__ import annotations


def an(word: object) -> str:
    """``a box``, ``an acquisition``: the word with its indefinite article."""
    text = str(word)
    return f"{'an' if text[:1].lower() in 'aeiou' else 'a'} {text}"
