"""Screens of the robochat app."""

from chatbot.tui.screens.chat import ChatScreen

__all__ = ["ChatScreen"]
