"""Widgets of the chat screen."""

from chatbot.tui.widgets.belief_panel import BeliefPanel
from chatbot.tui.widgets.conversation import ConversationLog, Turn
from chatbot.tui.widgets.history_input import HistoryInput
from chatbot.tui.widgets.scene_panel import ScenePanel, held_ids, last_target
from chatbot.tui.widgets.status_line import StatusLine, describe_state

__all__ = ["BeliefPanel", "ConversationLog", "Turn", "HistoryInput", "ScenePanel", "StatusLine",
           "describe_state", "held_ids", "last_target"]
