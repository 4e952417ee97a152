"""Transcripts: the YAML format, recording a conversation as it happens, replaying it, saving files.

    format.py    the v1 schema, loading with line-numbered errors, the append-only writer
    recorder.py  Recorder: the dialog's autosave (one file per scene)
    replay.py    replay a transcript through a fresh DialogManager and compare every turn
    saving.py    /save: writing scenes and transcripts where the user asks, safely
"""

from chatbot.transcripts.format import (
    Expect,
    Transcript,
    TranscriptError,
    Turn,
    load_transcript,
    parse_transcript,
)

# Only the format here: recorder and replay import the dialog, which records through this package.
__all__ = ["Expect", "Transcript", "TranscriptError", "Turn", "load_transcript", "parse_transcript"]
