"""Clarifying turns through the DialogManager: the asked object highlighted under every policy, the success target."""

from __future__ import annotations

import pytest


def asked_object(reply):
    return [e for e in reply.events if e.TYPE == "asked"][-1].object


@pytest.mark.parametrize("policy", ["pomdp", "heuristic", "generic"])
def test_the_asked_object_is_highlighted_under_every_policy(dm, policy):
    dm.set_policy(policy)
    reply = dm.handle("pick up the red block")
    assert reply.highlight == asked_object(reply)
    assert dm.handle("cancel").state["mode"] == "idle"


def test_a_success_target_is_set_checked_and_cleared(dm):
    try:
        assert any(e.TYPE == "refused" for e in dm.set_target("1.5").events)
        assert "0.99" in dm.set_target("0.99").text
        reply = dm.handle("pick up the red block")
        assert reply.state["mode"] == "clarifying"
        dm.handle("cancel")
    finally:
        assert "No success target" in dm.set_target("off").text
