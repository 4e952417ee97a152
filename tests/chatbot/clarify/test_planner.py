"""The exact depth-4 planner: parity with the naive ordered tree, picks when sure, asks when not."""

import numpy as np
import pytest

from chatbot.clarify.planner import plan, plan_naive


def _questions(rng, n):
    fit = np.clip(rng.random((2 * n, n)) - 0.4, 0, 1)
    fit[np.arange(n), np.arange(n)] = 1.0
    fit[n + np.arange(n), np.arange(n)] = 1.0
    return 0.01 + 0.98 * fit


@pytest.mark.parametrize("n, depth", [(2, 1), (2, 3), (3, 2), (3, 3), (2, 4), (4, 2)])
def test_parity_with_naive_tree(n, depth):
    rng = np.random.default_rng(n * 10 + depth)
    for _ in range(4):
        b = rng.dirichlet(np.ones(n))
        p_yes = _questions(rng, n)
        fast, slow = plan(b, p_yes, depth), plan_naive(b, p_yes, depth)
        assert (fast.action, fast.index) == (slow.action, slow.index)
        assert fast.value == pytest.approx(slow.value, abs=1e-9)
        assert np.allclose(fast.ask_values, slow.ask_values)


@pytest.mark.parametrize("rho", [0.3, 0.8])
def test_parity_with_corrections_in_the_plan(rho):
    rng = np.random.default_rng(7)
    for n, depth in [(2, 3), (3, 3)]:
        b = rng.dirichlet(np.ones(n))
        p_yes = _questions(rng, n)
        fast, slow = plan(b, p_yes, depth, corrections=rho), plan_naive(b, p_yes, depth, corrections=rho)
        assert (fast.action, fast.index) == (slow.action, slow.index)
        assert np.allclose(fast.ask_values, slow.ask_values)


def test_identical_questions_are_merged_without_changing_values():
    rng = np.random.default_rng(3)
    b = rng.dirichlet(np.ones(3))
    p_yes = _questions(rng, 3)
    doubled = np.vstack([p_yes, p_yes])
    assert plan(b, doubled, 3).value == pytest.approx(plan_naive(b, p_yes, 3).value)


def test_picks_when_confident_and_asks_when_not():
    p_yes = 0.01 + 0.98 * np.vstack([np.eye(3), np.eye(3)])
    assert plan([0.98, 0.01, 0.01], p_yes).action == "pick"
    assert plan([0.98, 0.01, 0.01], p_yes).index == 0
    assert plan([1 / 3] * 3, p_yes).action == "ask"


def test_useless_questions_are_not_asked():
    # every question fits every candidate (identical blue cups): asking cannot help, so pick
    p_yes = np.full((4, 2), 0.99)
    result = plan([0.5, 0.5], p_yes)
    assert result.action == "pick"


def test_informative_question_is_preferred_to_a_useless_one():
    useless = np.full(2, 0.99)  # "the blue cup?" for two blue cups
    left = np.array([0.99, 0.01])  # "the blue cup on the left?"
    result = plan([0.5, 0.5], np.vstack([useless, useless, left, 1 - left + 0.0]))
    assert result.action == "ask" and result.index >= 2


def test_equal_questions_go_to_the_most_specific():
    # two blue cups and a red one: "the blue cup?" and "the red cup?" are worth the same under
    # yes/no planning; the one that fits a single candidate is asked
    blue, red = 0.01 + 0.98 * np.array([1.0, 1.0, 0.0]), 0.01 + 0.98 * np.array([0.0, 0.0, 1.0])
    result = plan([1 / 3] * 3, np.vstack([blue, red]))
    assert result.action == "ask" and result.index == 1
    assert result.ask_values[0] == pytest.approx(result.ask_values[1])
