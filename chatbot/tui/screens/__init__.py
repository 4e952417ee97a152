"""Screens of the robochat app."""

from chatbot.tui.screens.chat import ChatScreen
from chatbot.tui.screens.help import HelpScreen

__all__ = ["ChatScreen", "HelpScreen"]
