"""Text from a file or a person made safe to show: one sanitiser for every output path.

A scene label, an object name, a file name or a typed line can carry terminal escape
sequences (ESC ] 0 ; title BEL, ESC [ 2 J), C1 controls that some terminals obey, bidi
overrides that make text read backwards (U+202E), or lone surrogates that no encoder can write
(a UnicodeEncodeError at the first print). `safe_text` shows all of them escaped, so the
person sees what the file said and the terminal obeys none of it. Newlines and tabs are kept
where the caller allows layout (`multiline=True`, for replies that are several lines).

Pure functions; nothing here imports textual, so the console, the TUI and error messages
share it.
"""

from __future__ import annotations

import re

# U+202A..U+202E (embeddings and overrides), U+2066..U+2069 (isolates), U+200E/U+200F and
# U+061C (marks): each changes the direction of the text after it.
BIDI_CONTROLS = frozenset(chr(c) for c in (*range(0x202A, 0x202F), *range(0x2066, 0x206A), 0x200E, 0x200F, 0x061C))

# C0 controls (ESC, BEL, ...), DEL, C1 controls (0x80-0x9F: CSI is 0x9B), lone surrogates,
# bidi controls; LINE SEPARATOR / PARAGRAPH SEPARATOR, which some terminals treat as newlines.
_UNSAFE = re.compile("[\x00-\x1f\x7f-\x9f\ud800-\udfff\u2028\u2029" + "".join(sorted(BIDI_CONTROLS)) + "]")
_LAYOUT = frozenset("\n\t")
_NAMES = {"\x1b": "\\x1b", "\x07": "\\x07", "\r": "\\r", "\n": "\\n", "\t": "\\t"}


def _escape(ch: str) -> str:
    if ch in _NAMES:
        return _NAMES[ch]
    code = ord(ch)
    if 0xD800 <= code <= 0xDFFF:
        return "\ufffd"  # a lone surrogate: not a character at all, so it cannot be shown
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}"


def safe_text(text: object, multiline: bool = False) -> str:
    """`text` with every control character, bidi control and lone surrogate made visible.

    Args:
        text: anything; non-strings go through str().
        multiline: keep newlines and tabs as they are (a reply's layout); otherwise they are
            escaped too (a file name, a label, one line of a log).

    Returns:
        Text that is safe to write to a terminal or a widget and to encode as UTF-8: ESC
        becomes '\\x1b', BEL '\\x07', U+202E '\\u202e', a C1 control '\\x9b', a lone
        surrogate U+FFFD.
    """
    s = text if isinstance(text, str) else str(text)
    if not _UNSAFE.search(s):
        return s
    if multiline:
        return _UNSAFE.sub(lambda m: m.group() if m.group() in _LAYOUT else _escape(m.group()), s)
    return _UNSAFE.sub(lambda m: _escape(m.group()), s)


def safe_name(name: object) -> str:
    """A file name or path shown in a message: one line, every unsafe character escaped."""
    return safe_text(name, multiline=False)


def is_safe(text: str, multiline: bool = True) -> bool:
    """True if `text` needs no escaping (what tests and the stress harness assert of output)."""
    return safe_text(text, multiline) == text


def unsafe_characters(text: str) -> list[str]:
    """The characters of `text` a terminal might obey (ESC, BEL, C1, bidi controls, surrogates)."""
    return [m.group() for m in _UNSAFE.finditer(text) if m.group() not in _LAYOUT]


__all__ = ["BIDI_CONTROLS", "safe_text", "safe_name", "is_safe", "unsafe_characters"]
