"""YAML composed with bounds: alias expansion counted while composing, raw control bytes named.

PyYAML composes an alias as a reference to the anchored node, so a 19 kB file can name ten
million nodes (an anchor of 2,000 ids reused 5,000 times) and every consumer that walks the
tree pays for all of them. `BoundedLoader` counts each node as it is composed, and each alias
as the whole size of the subtree it names (nodes and scalar characters), and stops with a
MarkedYAMLError at the alias that crosses the bound. A raw control byte (BEL, ESC) makes
PyYAML's reader raise a bare ReaderError before composing starts; `compose` reports it as a
line-numbered YAMLLimitError instead.

Errors:
    YAMLLimitError (ValueError)   a control byte, too many nodes or characters after
                                  expansion, or malformed YAML; the message names the line.
"""

from __future__ import annotations

import yaml
from yaml.composer import ComposerError

MAX_NODES = 1_000_000  # a 2 MB recorded transcript of ~10,000 turns composes to about 200,000
MAX_CHARACTERS = 8_000_000  # scalar text after expansion: four times the largest transcript file


class YAMLLimitError(ValueError):
    """YAML that cannot be composed within bounds; `line` is 1-based (None when unknown)."""

    def __init__(self, message: str, line: int | None = None) -> None:
        super().__init__(message)
        self.line = line


class BoundedLoader(yaml.SafeLoader):
    """A SafeLoader whose composer counts expanded nodes and characters and stops past a bound."""

    max_nodes = MAX_NODES
    max_characters = MAX_CHARACTERS

    def __init__(self, stream) -> None:
        super().__init__(stream)
        self.n_nodes = 0
        self.n_characters = 0
        self._sizes: dict[int, tuple[int, int]] = {}  # id(node) -> (nodes, characters) of its subtree

    def compose_node(self, parent, index):
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            node = super().compose_node(parent, index)
            nodes, chars = self._sizes.get(id(node), (1, 0))  # an anchor still being composed: itself
            self._add(nodes, chars, event.start_mark)
            return node
        start_nodes, start_chars = self.n_nodes, self.n_characters
        mark = self.peek_event().start_mark
        self._add(1, 0, mark)
        node = super().compose_node(parent, index)
        if isinstance(node, yaml.ScalarNode):
            self._add(0, len(node.value), mark)
        self._sizes[id(node)] = (self.n_nodes - start_nodes, self.n_characters - start_chars)
        return node

    def _add(self, nodes: int, chars: int, mark) -> None:
        self.n_nodes += nodes
        self.n_characters += chars
        if self.n_nodes > self.max_nodes:
            raise ComposerError(None, None, f"the document expands to over {self.max_nodes:,} values (YAML aliases "
                                "reused too often); write the values out, or split the file", mark)
        if self.n_characters > self.max_characters:
            raise ComposerError(None, None, f"the document expands to over {self.max_characters:,} characters of "
                                "text (YAML aliases reused too often); write the values out", mark)


def _reader_error(text: str, exc: yaml.reader.ReaderError) -> YAMLLimitError:
    line = text.count("\n", 0, max(exc.position, 0)) + 1
    ch = exc.character if isinstance(exc.character, str) else chr(exc.character)
    return YAMLLimitError(f"line {line}: a raw control character U+{ord(ch):04X} is not allowed in YAML; "
                          f"write it escaped inside double quotes (\"\\x{ord(ch):02x}\") or remove it", line)


def compose(text: str) -> tuple[yaml.Node | None, BoundedLoader]:
    """The root node of one YAML document, composed within bounds, and its loader (for constructing
    values from the nodes; already disposed of its stream).

    Raises:
        YAMLLimitError: a raw control character, a bound crossed, or malformed YAML; the message
            starts with 'line N:' where the line is known.
    """
    try:
        loader = BoundedLoader(text)
    except yaml.reader.ReaderError as exc:  # raised by the reader's printable check, before any parsing
        raise _reader_error(text, exc) from None
    try:
        return loader.get_single_node(), loader
    except yaml.reader.ReaderError as exc:
        raise _reader_error(text, exc) from None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark else None
        prefix = f"line {line}: " if line else ""
        raise YAMLLimitError(f"{prefix}bad YAML: {exc.problem or exc.context}", line) from None
    except (yaml.YAMLError, RecursionError) as exc:
        raise YAMLLimitError(f"bad YAML: {str(exc)[:200]}") from None
    finally:
        loader.dispose()


__all__ = ["MAX_NODES", "MAX_CHARACTERS", "YAMLLimitError", "BoundedLoader", "compose"]
