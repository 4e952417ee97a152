"""The conversation: dialog manager, routing, clarification, perspective, transcripts, TUI.

Only `chatbot/tui` imports Textual; everything else runs headless.
"""
