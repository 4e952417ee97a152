"""The output sanitiser: what a terminal could obey is shown escaped, nothing else changes."""

from __future__ import annotations

import pytest

from chatbot.text_safety import BIDI_CONTROLS, is_safe, safe_name, safe_text, unsafe_characters


def test_plain_text_and_unicode_pass_unchanged():
    for text in ("pick up the red block", "Grüße, 東京, emoji 🤖", "a\tb", ""):
        assert safe_text(text, multiline=True) == text


def test_osc_title_and_clear_screen_are_escaped():
    payload = "\x1b]0;PWNED\x07\x1b[2J"
    shown = safe_text(payload)
    assert shown == "\\x1b]0;PWNED\\x07\\x1b[2J"
    assert "\x1b" not in shown and "\x07" not in shown


@pytest.mark.parametrize("code", [*range(0x00, 0x20), 0x7F, *range(0x80, 0xA0)])
def test_every_c0_and_c1_control_is_escaped_on_one_line(code):
    shown = safe_text(f"a{chr(code)}b")
    assert chr(code) not in shown and shown.startswith("a\\") and shown.endswith("b")


@pytest.mark.parametrize("ch", sorted(BIDI_CONTROLS) + ["\u2028", "\u2029"])
def test_bidi_controls_and_line_separators_are_escaped(ch):
    shown = safe_text(f"label{ch}txt")
    assert ch not in shown and f"\\u{ord(ch):04x}" in shown
    assert {chr(c) for c in range(0x202A, 0x202F)} | {chr(c) for c in range(0x2066, 0x206A)} <= BIDI_CONTROLS


def test_lone_surrogates_become_replacement_characters_that_encode():
    shown = safe_text("box \ud800 and \udfff")
    assert shown == "box \ufffd and \ufffd"
    shown.encode("utf-8")  # would raise UnicodeEncodeError before


def test_multiline_keeps_layout_but_not_carriage_returns():
    assert safe_text("one\ntwo\tthree", multiline=True) == "one\ntwo\tthree"
    assert safe_text("one\rtwo", multiline=True) == "one\\rtwo"
    assert safe_text("one\ntwo") == "one\\ntwo"


def test_file_names_are_one_line_and_escaped():
    assert safe_name("o\x1b[31m.yaml") == "o\\x1b[31m.yaml"
    assert safe_name(b"x".decode()) == "x"


def test_is_safe_and_unsafe_characters_agree():
    assert is_safe("plain\ntext")
    assert not is_safe("a\u202eb")
    assert unsafe_characters("a\x1bb\u202ec\n") == ["\x1b", "\u202e"]
    assert is_safe(safe_text("\x1b\x07\u202e\ud800\x9b", multiline=True))
